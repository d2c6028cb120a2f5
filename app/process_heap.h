// SPDX-License-Identifier: AGPL-3.0-or-later
/// The allocator settings of the vtmesh process (glibc malloc), set once at the start of main.
///
/// A mesh of half a million hexes lives in a few dozen vectors of 10 to 50 MB each (nodes,
/// elements, the check's face records, the writers' buffers), made, grown and freed stage
/// after stage. With glibc's defaults every block above 32 MB is a fresh mmap and every freed
/// one goes back to the kernel, so each stage touches new pages, and each 4 KiB page costs a
/// page fault: on a virtual machine with paravirtualised paging those faults were a fifth of
/// the CPU time of `vtmesh mesh` at 475k hexes. The settings:
///   - blocks up to 1 GiB come from the heap and freed memory stays in it (reused by the next
///     stage without faults); all threads share the one heap (one arena);
///   - 1 GiB of address space is reserved for the heap up front and marked for transparent
///     huge pages (madvise MADV_HUGEPAGE; a 2 MiB page costs one fault, not 512).
/// Costs: the resident size stays at its peak until exit, rounded up to 2 MiB pages; nothing
/// else. Results do not depend on these settings (no output depends on addresses).
/// Other C libraries: nothing is changed (the function reports false for both).
#pragma once

namespace vtm::app {

struct HeapSettings {
  bool kept = false;        // large blocks from the heap, freed memory kept, one arena
  bool huge_pages = false;  // the reserved heap is marked for transparent huge pages
};

/// Pre: called before the process allocates much and before it starts threads (main).
/// Post: the settings above, as far as the C library and kernel accept them. Never throws.
HeapSettings tune_process_heap();

}  // namespace vtm::app
