// trimHeap gives back freed memory that free() itself keeps: the middle of an arena whose top
// is still in use.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "footpath_nav/memory/heap_trim.h"

namespace footpath_nav {
namespace {

constexpr std::size_t kMB = 1024 * 1024;

TEST(HeapTrim, ResidentBytesIsThisProcesssResidentSet) {
  const std::size_t before = residentBytes();
  ASSERT_GT(before, 0u);
  std::vector<char> touched(64 * kMB);
  std::memset(touched.data(), 1, touched.size());  // mmapped and faulted in: resident now
  EXPECT_GE(residentBytes(), before + 60 * kMB);
}

TEST(HeapTrim, ReturnsFreedMemoryThatFreeKeeps) {
  // 2 KB blocks are below glibc's mmap threshold: they come from the arena. Freeing all but the
  // last leaves a 100 MB hole under a live block, which free() does not give back.
  std::vector<std::unique_ptr<char[]>> blocks;
  constexpr std::size_t kBlock = 2048;
  for (std::size_t i = 0; i < 100 * kMB / kBlock; ++i) {
    blocks.emplace_back(new char[kBlock]);
    std::memset(blocks.back().get(), 1, kBlock);
  }
  std::unique_ptr<char[]> top(new char[kBlock]);
  std::memset(top.get(), 1, kBlock);
  const HeapUse live = heapUse();
  blocks.clear();
  const std::size_t held = residentBytes();
  // The hole is freed but held: in_use fell by it, free_held rose by it.
  const HeapUse freed = heapUse();
  EXPECT_LE(freed.in_use + 90 * kMB, live.in_use);
  EXPECT_GE(freed.free_held, 90 * kMB);

  const HeapTrimResult r = trimHeap();
  EXPECT_TRUE(r.released);
  EXPECT_GE(r.resident_before, held - 4 * kMB);
  EXPECT_LE(r.resident_after + 80 * kMB, r.resident_before)
      << "before " << r.resident_before / kMB << " MB, after " << r.resident_after / kMB << " MB";
  EXPECT_EQ(top[0], 1);  // live memory untouched
  EXPECT_LE(r.heap.in_use, freed.in_use + kMB);  // trimming frees nothing that is live
}

TEST(HeapTrim, HeapUseCountsLiveBlocksMappedOrNot) {
  const HeapUse before = heapUse();
  std::vector<char> big(64 * kMB);  // above the mmap threshold: a block of its own
  std::vector<std::unique_ptr<char[]>> small;
  for (int i = 0; i < 1000; ++i) small.emplace_back(new char[16 * 1024]);  // 16 MB in the arena
  const HeapUse after = heapUse();
  EXPECT_GE(after.in_use, before.in_use + 78 * kMB);
  EXPECT_GE(after.mmapped, before.mmapped + 64 * kMB);
  EXPECT_LE(after.mmapped, after.in_use);
}

TEST(HeapTrim, NothingToGiveBackIsNoError) {
  trimHeap();
  const HeapTrimResult r = trimHeap();
  EXPECT_GT(r.resident_after, 0u);
  EXPECT_LE(r.resident_after, r.resident_before + kMB);
}

// Last in this file: the threshold holds for the rest of the process.
TEST(HeapTrim, BlocksAboveAFixedMmapThresholdGoBackOnFree) {
  ASSERT_TRUE(setMmapThreshold(kMB));
  // Freeing an 8 MB mapped block would raise glibc's own threshold to 8 MB, and then a 3 MB cloud
  // would come from an arena and stay resident once freed; a fixed threshold is not raised.
  { std::unique_ptr<char[]> raise(new char[8 * kMB]); }
  const HeapUse before = heapUse();
  std::unique_ptr<char[]> cloud(new char[3 * kMB]);
  std::memset(cloud.get(), 1, 3 * kMB);
  EXPECT_GE(heapUse().mmapped, before.mmapped + 3 * kMB);
  const std::size_t resident = residentBytes();
  cloud.reset();
  EXPECT_LE(residentBytes() + 2 * kMB, resident);  // back at free(), no trim needed
  EXPECT_FALSE(setMmapThreshold(64 * kMB));  // glibc's limit is 32 MB
}

}  // namespace
}  // namespace footpath_nav
