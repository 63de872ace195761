// Giving the pages of freed heap memory back to the kernel (glibc's malloc_trim). ROS-free.
//
// glibc keeps what free() returns mapped unless it lies at the top of its arena; a manager whose
// threads allocate and free clouds of many sizes in several arenas then holds tens of MB more
// than it uses, rising and falling with fragmentation. Trimming now and then keeps the resident
// set at what is live, so that a real leak is what shows as growth.
#pragma once

#include <cstddef>

namespace footpath_nav {

// This process's resident set in bytes (/proc/self/statm); 0 where it cannot be read.
std::size_t residentBytes();

// What malloc holds, summed over its arenas (glibc's mallinfo2), in bytes: what RSS alone cannot
// tell apart, live data from freed memory kept mapped.
struct HeapUse {
  std::size_t in_use = 0;  // allocated and not freed, mmapped blocks included
  std::size_t free_held = 0;  // freed but kept by the arenas (resident only where touched)
  std::size_t mmapped = 0;  // of in_use, the blocks malloc mapped one by one
};
HeapUse heapUse();

struct HeapTrimResult {
  std::size_t resident_before = 0;  // bytes
  std::size_t resident_after = 0;
  bool released = false;  // malloc_trim gave some memory back
  HeapUse heap;  // after the trim
};

// Allocations of at least `bytes` get pages of their own from the kernel and give them back on
// free (glibc's M_MMAP_THRESHOLD; set, glibc no longer raises it as large blocks are freed).
// Without it, after the first multi-MB cloud is freed the clouds come from the arenas, whose
// freed pages stay resident between trims. Returns false if glibc refuses (above 32 MB).
bool setMmapThreshold(std::size_t bytes);

// Returns the whole free pages of every malloc arena to the kernel. Takes each arena's lock in
// turn (milliseconds on a few hundred MB), so call it from a timer, not per message.
HeapTrimResult trimHeap();

}  // namespace footpath_nav
