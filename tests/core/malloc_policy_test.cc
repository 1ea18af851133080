#include "core/malloc_policy.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>

namespace ft {
namespace {

void* volatile g_escape = nullptr;  // so that the compiler cannot elide the allocations

// Blocks of a few MiB come from the heap once the policy is set (glibc's default maps every
// block over 128 kB on its own until a freed one raises the threshold).
TEST(MallocPolicyTest, KeepsBlocksOfAFewMiBInTheHeap) {
  if (!MallocIsGlibcs()) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  ASSERT_TRUE(KeepLargeBuffersInHeap());
  const std::size_t mapped_before = mallinfo2().hblks;
  void* block = std::malloc(8 << 20);
  ASSERT_NE(block, nullptr);
  g_escape = block;
  std::memset(block, 1, 8 << 20);
  EXPECT_EQ(mallinfo2().hblks, mapped_before);
  std::free(g_escape);
}

TEST(MallocPolicyTest, LeavesMallocTunablesOfTheUserAlone) {
  if (!MallocIsGlibcs()) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  ASSERT_EQ(setenv("GLIBC_TUNABLES", "glibc.malloc.mmap_threshold=131072", 1), 0);
  EXPECT_FALSE(KeepLargeBuffersInHeap());
  ASSERT_EQ(setenv("GLIBC_TUNABLES", "glibc.cpu.hwcaps=-AVX512F", 1), 0);
  EXPECT_TRUE(KeepLargeBuffersInHeap());
  unsetenv("GLIBC_TUNABLES");
}

}  // namespace
}  // namespace ft
