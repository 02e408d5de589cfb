// db/key_index: case keys parse as the 64-bit values they spell, and the index finds every
// key it holds at its position and no key it lacks, whatever the keys look like.
#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "db/key_index.hpp"

using offrisk::db::case_key_value;
using offrisk::db::KeyIndex;

namespace {

// every key of keys found at its position, in one batch of all of them, in reverse order
void check_finds_all(const std::vector<std::uint64_t>& keys) {
  const KeyIndex index(keys);
  std::vector<std::uint64_t> in(keys.rbegin(), keys.rend());
  std::vector<std::int64_t> out(in.size(), -2);
  index.find(in.data(), in.size(), out.data());
  for (std::size_t j = 0; j < in.size(); ++j) {
    CAPTURE(j);
    REQUIRE(out[j] == static_cast<std::int64_t>(keys.size() - 1 - j));
  }
}

}  // namespace

TEST_SUITE("db/key_index") {
  TEST_CASE("a case key is the number its 16 hex digits spell, and nothing else is a key") {
    CHECK(case_key_value("0000000000000000") == std::uint64_t{0});
    CHECK(case_key_value("00000000000000ff") == std::uint64_t{255});
    CHECK(case_key_value("0123456789abcdef") == std::uint64_t{0x0123456789abcdefull});
    CHECK(case_key_value("ffffffffffffffff") == std::numeric_limits<std::uint64_t>::max());
    CHECK_FALSE(case_key_value("00000000000000FF"));   // upper case: run_case's CHECK forbids it
    CHECK_FALSE(case_key_value("000000000000000"));    // 15 digits
    CHECK_FALSE(case_key_value("00000000000000000"));  // 17
    CHECK_FALSE(case_key_value("000000000000000g"));
    CHECK_FALSE(case_key_value(""));
  }

  TEST_CASE("every key is found at its position, hashed keys and structured ones alike") {
    std::vector<std::uint64_t> keys;
    SUBCASE("FNV-like keys") {
      std::uint64_t h = 14695981039346656037ull;
      for (int i = 0; i < 5000; ++i) keys.push_back(h = (h ^ static_cast<std::uint64_t>(i)) * 1099511628211ull);
    }
    SUBCASE("consecutive keys, as a synthetic store numbers its Cases") {
      for (std::uint64_t i = 0; i < 5000; ++i) keys.push_back(i);
    }
    SUBCASE("keys that differ only in their top bits") {
      for (std::uint64_t i = 0; i < 5000; ++i) keys.push_back(i << 51);
    }
    SUBCASE("one key") { keys.push_back(42); }
    check_finds_all(keys);
  }

  TEST_CASE("a key the index lacks is not found, nor is anything in an empty index") {
    const std::vector<std::uint64_t> keys{1, 2, 3, 1000, std::numeric_limits<std::uint64_t>::max()};
    const KeyIndex index(keys);
    const std::uint64_t in[] = {0, 4, 999, 1001, std::numeric_limits<std::uint64_t>::max() - 1, 3};
    std::int64_t out[6];
    index.find(in, 6, out);
    CHECK(out[0] == -1);
    CHECK(out[1] == -1);
    CHECK(out[2] == -1);
    CHECK(out[3] == -1);
    CHECK(out[4] == -1);
    CHECK(out[5] == 2);

    const std::vector<std::uint64_t> none;
    const KeyIndex empty(none);
    std::int64_t one = -2;
    empty.find(in, 1, &one);
    CHECK(one == -1);
    empty.find(in, 0, &one);  // an empty batch writes nothing
    CHECK(one == -1);
  }
}
