// The case-key index of key_index.hpp.
#include "db/key_index.hpp"

namespace offrisk::db {

std::optional<std::uint64_t> case_key_value(std::string_view key) noexcept {
  if (key.size() != 16) return std::nullopt;
  std::uint64_t v = 0;
  for (const char ch : key) {
    unsigned d;
    if (ch >= '0' && ch <= '9')
      d = static_cast<unsigned>(ch - '0');
    else if (ch >= 'a' && ch <= 'f')
      d = static_cast<unsigned>(ch - 'a' + 10);
    else
      return std::nullopt;
    v = v << 4 | d;
  }
  return v;
}

KeyIndex::KeyIndex(const std::vector<std::uint64_t>& keys) : keys_(keys) {
  while ((std::size_t{1} << bits_) < 2 * keys.size()) ++bits_;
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
