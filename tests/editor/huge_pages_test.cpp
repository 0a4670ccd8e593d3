// The executable's operator new and delete (editor/huge_pages.cpp), linked into this test
// program as into the geotext executable.
#include "editor/huge_pages.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace geotext {
namespace {

constexpr std::size_t kTwoMiB = std::size_t{2} << 20;

bool aligned_2mib(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % kTwoMiB == 0; }

// The VmFlags line of the mapping of /proc/self/smaps that holds p ("" if none does).
std::string vm_flags_of(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= address && address < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

TEST(HugePages, LargeBlocksAreAlignedWritableAndCounted) {
  const LargeBlockCounts before = large_block_counts();
  const std::size_t n = 5 * kTwoMiB + 123;
  char* p = static_cast<char*>(::operator new(n));
  EXPECT_TRUE(aligned_2mib(p));
  EXPECT_EQ(large_block_counts().live, before.live + 1);
  EXPECT_EQ(large_block_counts().handed_out, before.handed_out + 1);
  std::memset(p, 0x5a, n);  // every byte of the request is ours
  EXPECT_EQ(p[0], 0x5a);
  EXPECT_EQ(p[n - 1], 0x5a);
  ::operator delete(p);
  EXPECT_EQ(large_block_counts().live, before.live);
}

TEST(HugePages, LargeBlocksAreMarkedForHugePages) {
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage"))
    GTEST_SKIP() << "this kernel has no transparent huge pages";
  std::unique_ptr<char[]> block(new char[4 * kTwoMiB]);
  const std::string flags = vm_flags_of(block.get());
  ASSERT_FALSE(flags.empty()) << "no mapping holds the block";
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
}

TEST(HugePages, SmallBlocksStayWithMalloc) {
  const LargeBlockCounts before = large_block_counts();
  std::vector<std::unique_ptr<int[]>> small;
  for (int i = 0; i < 1000; ++i) small.emplace_back(new int[64 + i]);
  std::vector<char> just_under(kLargeBlock - 1);
  EXPECT_EQ(large_block_counts().handed_out, before.handed_out);
}

// Below kLargeBlock malloc serves the block, from its heap rather than a mapping of the
// block's own (glibc's default from 128 KiB on), so that it is reused once freed.
TEST(HugePages, MidSizedBlocksStayOnMallocsHeap) {
  const std::size_t mapped_before = mallinfo2().hblks;
  std::unique_ptr<char[]> block(new char[600 << 10]);
  std::memset(block.get(), 1, 600 << 10);
  EXPECT_EQ(mallinfo2().hblks, mapped_before);
}

TEST(HugePages, AFreedBlockIsReusedForTheNextOfItsSize) {
  void* first = ::operator new(3 * kTwoMiB);
  ::operator delete(first, 3 * kTwoMiB);
  const LargeBlockCounts freed = large_block_counts();
  EXPECT_GE(freed.cached, 1);
  void* second = ::operator new(3 * kTwoMiB - 4096);
  EXPECT_EQ(second, first);
  EXPECT_EQ(large_block_counts().reused, freed.reused + 1);
  ::operator delete(second);
}

// The cache holds 256 MiB: freeing five blocks of 64 MiB gives the oldest back to the kernel
// (its address is no longer mapped) and keeps the newest for the next block of its size.
TEST(HugePages, TheCacheGivesBackTheOldestBlocksPastItsSize) {
  constexpr std::size_t kBlock = std::size_t{64} << 20;
  std::vector<void*> blocks;
  for (int i = 0; i < 5; ++i) blocks.push_back(::operator new(kBlock));
  for (void* b : blocks) ::operator delete(b);
  unsigned char page = 0;
  errno = 0;
  EXPECT_EQ(mincore(blocks.front(), 4096, &page), -1);
  EXPECT_EQ(errno, ENOMEM);
  EXPECT_EQ(mincore(blocks.back(), 4096, &page), 0);
  void* again = ::operator new(kBlock);
  EXPECT_EQ(again, blocks.back());
  ::operator delete(again);
}

TEST(HugePages, AMuchLargerFreedBlockIsNotHandedOutForASmallOne) {
  void* big = ::operator new(40 * kTwoMiB);
  ::operator delete(big);
  void* small = ::operator new(kLargeBlock);
  EXPECT_NE(small, big);
  ::operator delete(small);
}

TEST(HugePages, ImpossibleRequestsFailAsTheStandardSays) {
  const std::size_t absurd = std::size_t{1} << 62;
  EXPECT_EQ(::operator new(absurd, std::nothrow), nullptr);
  EXPECT_EQ(::operator new[](absurd, std::nothrow), nullptr);
  EXPECT_THROW((void)::operator new(absurd), std::bad_alloc);
  // The new-handler is called until it gives up.
  static int calls = 0;
  calls = 0;
  std::set_new_handler([] {
    if (++calls == 3) std::set_new_handler(nullptr);
  });
  EXPECT_THROW((void)::operator new(absurd), std::bad_alloc);
  EXPECT_EQ(calls, 3);
  void* empty = ::operator new(0);  // a unique, non-null pointer
  EXPECT_NE(empty, nullptr);
  ::operator delete(empty);
}

TEST(HugePages, ThreadsAllocatingAndFreeingTogetherLeaveNothingBehind) {
  const LargeBlockCounts before = large_block_counts();
  auto churn = [](int seed) {
    std::vector<std::vector<std::uint32_t>> held;
    for (int i = 0; i < 200; ++i) {
      const std::size_t n = (i % 3 == 0) ? (300000 + 7919 * ((i + seed) % 50)) : 50 + i;
      held.emplace_back(n, static_cast<std::uint32_t>(i + seed));
      if (held.size() > 6) held.erase(held.begin());
      for (const auto& v : held) ASSERT_EQ(v.front(), v.back());
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back(churn, t);
  for (auto& t : threads) t.join();
  const LargeBlockCounts after = large_block_counts();
  EXPECT_EQ(after.live, before.live);
  EXPECT_GT(after.handed_out, before.handed_out);
}

}  // namespace
}  // namespace geotext
