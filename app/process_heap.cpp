// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/process_heap.h"

#include <cstdint>
#include <cstdlib>
#include <limits>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace vtm::app {

HeapSettings tune_process_heap() {
  HeapSettings s;
#if defined(__GLIBC__)
  constexpr std::size_t kReserve = std::size_t{1} << 30;
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;  // 2 MiB, x86-64's huge page
  s.kept = mallopt(M_MMAP_THRESHOLD, static_cast<int>(kReserve)) == 1 &&
           mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max()) == 1 && mallopt(M_ARENA_MAX, 1) == 1;
  if (!s.kept) return s;
  // One block of (almost) the reserve grows the heap; freed, it stays as the heap's free top
  // (the trim threshold is above it), so later blocks are carved from the marked range.
  void* block = std::malloc(kReserve - (std::size_t{1} << 20));
  if (!block) return s;
  const auto begin = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t lo = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t hi = (begin + kReserve - (std::size_t{1} << 20)) & ~(kHuge - 1);
  s.huge_pages = hi > lo && madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE) == 0;
  std::free(block);
#endif
  return s;
}

}  // namespace vtm::app
