// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/process_heap.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

using namespace vtm;

TEST_CASE("app/process_heap: large blocks come from the heap and freed memory stays in it", "[app]") {
#if defined(__GLIBC__)
  const app::HeapSettings s = app::tune_process_heap();
  REQUIRE(s.kept);
  // glibc's default puts a 64 MiB block in an mmap of its own (hblks counts those) and gives
  // it back to the kernel when freed.
  const std::size_t mmapped = mallinfo2().hblks;
  const std::size_t size = std::size_t{64} << 20;
  char* block = static_cast<char*>(std::malloc(size));
  REQUIRE(block != nullptr);
  std::memset(block, 1, size);
  CHECK(mallinfo2().hblks == mmapped);
  const std::size_t before_free = mallinfo2().arena;
  std::free(block);
  CHECK(mallinfo2().arena == before_free);  // not trimmed: the next stage reuses the pages
#else
  const app::HeapSettings s = app::tune_process_heap();
  CHECK_FALSE(s.kept);
  CHECK_FALSE(s.huge_pages);
#endif
}
