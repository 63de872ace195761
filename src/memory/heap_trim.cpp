#include "footpath_nav/memory/heap_trim.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdio>

namespace footpath_nav {

std::size_t residentBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  unsigned long size = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  if (n != 2) return 0;
  return static_cast<std::size_t>(resident) * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

HeapUse heapUse() {
  const struct mallinfo2 m = mallinfo2();
  HeapUse u;
  u.in_use = m.uordblks + m.hblkhd;
  u.free_held = m.fordblks;
  u.mmapped = m.hblkhd;
  return u;
}

bool setMmapThreshold(std::size_t bytes) {
  if (bytes > std::size_t(32) * 1024 * 1024) return false;
  return mallopt(M_MMAP_THRESHOLD, static_cast<int>(bytes)) == 1;
}

HeapTrimResult trimHeap() {
  HeapTrimResult r;
  r.resident_before = residentBytes();
  r.released = malloc_trim(0) != 0;
  r.resident_after = residentBytes();
  r.heap = heapUse();
  return r;
}

}  // namespace footpath_nav
