#include "common/huge_pages.hpp"

#include <climits>
#include <cstdint>
#include <cstdlib>
#include <sys/mman.h>
#include <unistd.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace midas {

namespace {
constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
}

void advise_huge_pages(const void* p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  if (!p || bytes < 2 * kHuge) return;
  auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice: errors ignored
#else
  (void)p;
  (void)bytes;
#endif
}

#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
// glibc serves the main thread's small blocks from the top of a heap that it grows with sbrk, and
// keeps M_TOP_PAD bytes of room there when it grows or trims. So: raise the pad to `bytes`, make
// the heap grow once by taking the room left at the top in blocks small enough never to be mapped
// apart (the mmap threshold is at least 128 KB), give them back (they merge into the top, which
// the pad keeps from being trimmed), and advise huge pages on the top, not touched yet. Setting
// the pad also ends glibc's adjusting of the mmap threshold for the rest of the process.
HugePageHeap::HugePageHeap(std::size_t bytes) {
  constexpr std::size_t kBlock = 64 * 1024;
  if (bytes < 2 * kHuge || bytes > INT_MAX / 2 || ::gettid() != ::getpid()) return;
  active_ = true;
  ::mallopt(M_TOP_PAD, static_cast<int>(bytes));
  if (::mallinfo2().keepcost < bytes) {
    void* first = nullptr;  // the blocks are chained through their first word: no other allocation
    void** last = &first;
    const void* end = ::sbrk(0);
    for (std::size_t taken = 0; ::sbrk(0) == end && taken <= bytes + kBlock; taken += kBlock) {
      void* p = std::malloc(kBlock);
      if (!p) break;
      *last = p;
      last = static_cast<void**>(p);
      *last = nullptr;
    }
    for (void* p = first; p;) {
      void* next = *static_cast<void**>(p);
      std::free(p);
      p = next;
    }
  }
  std::size_t top = ::mallinfo2().keepcost;  // the main heap's top, which ends at the break
  const auto* brk = static_cast<const char*>(::sbrk(0));
  advise_huge_pages(brk - top, top);
}

HugePageHeap::~HugePageHeap() {
  if (active_) ::mallopt(M_TOP_PAD, 128 * 1024);  // glibc's default (mallopt(3))
}
#else
HugePageHeap::HugePageHeap(std::size_t) {}
HugePageHeap::~HugePageHeap() = default;
#endif

}  // namespace midas
