// A hint to the kernel to back a large, not yet touched buffer with transparent huge
// pages. Why: the first touch of each 4 KiB page of a fresh allocation costs a page fault,
// ~12 µs each on this project's VM (64 MiB: 200 ms), which made filling the risk table of
// a 1 000 000-Case store a tenth of its read; with 2 MiB pages the same 64 MiB takes
// 6-10 ms. Linux with transparent_hugepage in "madvise" or "always" mode; elsewhere, or
// when the kernel declines, nothing changes. Only whole 2 MiB pages inside the buffer are
// advised, so memory around it is untouched. Contents and results are unaffected.
#pragma once
#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace offrisk::db {

inline void advise_huge_pages(void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // a hint: errors ignored
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace offrisk::db
