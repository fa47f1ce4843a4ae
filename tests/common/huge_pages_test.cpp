// HugePageHeap: on glibc's main thread it grows the heap at once and advises huge pages on the
// room, which the small blocks allocated next then fill without growing the heap again.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/huge_pages.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define MIDAS_OWN_MALLOC 1  // the sanitizer's allocator does not grow the heap with sbrk
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MIDAS_OWN_MALLOC 1
#endif
#endif

namespace midas {
namespace {

#if defined(__GLIBC__) && !defined(MIDAS_OWN_MALLOC)
// The VmFlags line of the mapping of /proc/self/smaps that holds `address`.
std::string vm_flags_at(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  auto a = reinterpret_cast<std::uintptr_t>(address);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t from = 0, to = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> from >> dash >> to && dash == '-' && line.find(' ') != std::string::npos &&
        line.find(':') > line.find(' ')) {
      inside = from <= a && a < to;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return {};
}

bool transparent_huge_pages_off() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string setting((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return setting.empty() || setting.find("[never]") != std::string::npos;
}
#endif

TEST(HugePageHeap, GrowsTheHeapOnceAndTheSmallBlocksFillIt) {
#if !defined(__GLIBC__) || defined(MIDAS_OWN_MALLOC)
  GTEST_SKIP() << "only glibc's own allocator grows the heap with sbrk";
#else
  constexpr std::size_t kRoom = 32u << 20;
  const char* before = static_cast<const char*>(::sbrk(0));
  std::vector<void*> blocks;
  {
    HugePageHeap heap(kRoom);
    const char* grown = static_cast<const char*>(::sbrk(0));
    EXPECT_GE(static_cast<std::size_t>(grown - before), kRoom - (1u << 20));
    if (!transparent_huge_pages_off()) {
      std::string flags = vm_flags_at(grown - (4u << 20));
      EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
    }
    // 24 MB in blocks of the size a scenario's states and calls take: all from the room.
    for (int i = 0; i < 100000; ++i) blocks.push_back(std::malloc(240));
    EXPECT_EQ(static_cast<const char*>(::sbrk(0)), grown);
  }
  for (void* p : blocks) std::free(p);
  void* after = std::malloc(1000);  // the heap still serves after the holder is gone
  EXPECT_NE(after, nullptr);
  std::free(after);
#endif
}

TEST(HugePageHeap, LeavesTheHeapAloneForLittle) {
  const void* before = ::sbrk(0);
  { HugePageHeap heap(1u << 20); }
  EXPECT_EQ(::sbrk(0), before);
}

}  // namespace
}  // namespace midas
