// Case keys (risk/matrix.hpp: 16 lower-case hex digits of a 64-bit FNV-1a hash) to their
// position in a list, for the risk reader's join of outcome rows to their Cases
// (db/risk_reader.cpp) when the rows do not come in the order of the Cases.
//
// Open addressing with linear probing over a power-of-two table at most half full; a slot
// holds an index into the key list (+1; 0 is empty), and the slot of a key is its top bits
// after a multiplication by 2^64/φ (Fibonacci hashing), so that keys that are not hashes
// (a synthetic or hand-edited store) spread as well as FNV keys do.
//
// Why batches: between two outcome rows SQLite walks its pages and evicts the table from
// the cache, so a lookup one row at a time costs two misses to memory (slot, then key):
// 0.3 s for 1 000 000 shuffled rows. find() takes a batch and prefetches every slot, then
// every key, before it compares, so the misses overlap.
//
// Build O(n), 4 bytes per slot (8 MB for 1 000 000 keys); no allocation after it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace offrisk::db {

/// The value of a case key; nullopt unless key is 16 lower-case hex digits.
std::optional<std::uint64_t> case_key_value(std::string_view key) noexcept;

class KeyIndex {
 public:
  /// Indexes keys, which must outlive the index and hold each key at most once (run_case's
  /// primary key) and fewer than 2^31 keys.
  explicit KeyIndex(const std::vector<std::uint64_t>& keys);

  /// For each of the n keys at keys_in, its position in the indexed list, or -1 when it
  /// is not there, into out[0..n).
  void find(const std::uint64_t* keys_in, std::size_t n, std::int64_t* out) const noexcept;

 private:
  std::size_t slot(std::uint64_t key) const noexcept {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - bits_));
  }
  const std::vector<std::uint64_t>& keys_;
  int bits_ = 1;
  std::vector<std::uint32_t> slots_;
};

}  // namespace offrisk::db
