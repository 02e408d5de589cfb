// The case-key index of key_index.hpp.
#include "db/key_index.hpp"

#include <array>

#include "db/huge_pages.hpp"

namespace offrisk::db {

namespace {

// the value of each character as a lower-case hex digit; 0x10 for any other. A table and
// not comparisons: the digits of hash keys are random, and a branch per character
// mispredicted so often that parsing took 15 % of a 1 000 000-Case read.
constexpr std::array<std::uint8_t, 256> kHexDigit = [] {
  std::array<std::uint8_t, 256> t{};
  for (auto& v : t) v = 0x10;
  for (int c = '0'; c <= '9'; ++c) t[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(c - '0');
  for (int c = 'a'; c <= 'f'; ++c) t[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(c - 'a' + 10);
  return t;
}();

}  // namespace

std::optional<std::uint64_t> case_key_value(std::string_view key) noexcept {
  if (key.size() != 16) return std::nullopt;
  std::uint64_t v = 0;
  unsigned bad = 0;
  for (const char ch : key) {
    const unsigned d = kHexDigit[static_cast<unsigned char>(ch)];
    bad |= d;
    v = v << 4 | (d & 0xF);
  }
  if (bad & 0x10) return std::nullopt;
  return v;
}

KeyIndex::KeyIndex(const std::vector<std::uint64_t>& keys) : keys_(keys) {
  while ((std::size_t{1} << bits_) < 2 * keys.size()) ++bits_;
  slots_.reserve(std::size_t{1} << bits_);
  advise_huge_pages(slots_.data(), slots_.capacity() * sizeof(std::uint32_t));
  slots_.assign(std::size_t{1} << bits_, 0);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    std::size_t s = slot(keys[i]);
    while (slots_[s] != 0) s = (s + 1) & mask;
    slots_[s] = static_cast<std::uint32_t>(i + 1);
  }
}

void KeyIndex::find(const std::uint64_t* keys_in, std::size_t n, std::int64_t* out) const noexcept {
  const std::size_t mask = slots_.size() - 1;
  // three passes, so that the misses to memory of one pass overlap: the slots, the keys
  // they name, then the probes (a first-slot hit needs no new line)
  for (std::size_t j = 0; j < n; ++j) __builtin_prefetch(&slots_[slot(keys_in[j])]);
  for (std::size_t j = 0; j < n; ++j)
    if (const std::uint32_t i = slots_[slot(keys_in[j])]; i != 0) __builtin_prefetch(&keys_[i - 1]);
  for (std::size_t j = 0; j < n; ++j) {
    out[j] = -1;
    for (std::size_t s = slot(keys_in[j]);; s = (s + 1) & mask) {
      const std::uint32_t i = slots_[s];
      if (i == 0) break;
      if (keys_[i - 1] == keys_in[j]) {
        out[j] = std::int64_t{i} - 1;
        break;
      }
    }
  }
}

}  // namespace offrisk::db
