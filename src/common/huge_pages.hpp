#pragma once
// Asks the kernel to back large blocks with huge pages (2 MB) where it can: a first load of a
// 100,000-state scenario touches some 100 MB that the process never had, and each 4 KB page costs
// a page fault (3 to 15 us on the development machine), 512 of them per huge page. Advice only:
// nothing changes where transparent huge pages are off, and the memory is used as before.
#include <cstddef>
#include <vector>

namespace midas {

// For the whole 2 MB pages inside [p, p + bytes); blocks under 4 MB are left alone.
void advise_huge_pages(const void* p, std::size_t bytes);

// For the storage a vector has reserved (its capacity, touched or not yet).
template <class T>
void advise_huge_pages(const std::vector<T>& v) {
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// While it lives, the small blocks the calling thread allocates come from huge pages, for about
// `bytes` of them: a reader that builds a model of many small strings and vectors (a 100,000-state
// scenario is 400,000 blocks) holds one while it reads. With glibc, on the main thread, it grows
// the heap by `bytes` at once and advises huge pages on that room; elsewhere, or for less than
// 4 MB, it does nothing. Growth beyond `bytes` comes in 4 KB pages as usual.
class HugePageHeap {
 public:
  explicit HugePageHeap(std::size_t bytes);
  ~HugePageHeap();
  HugePageHeap(const HugePageHeap&) = delete;
  HugePageHeap& operator=(const HugePageHeap&) = delete;

 private:
  bool active_ = false;
};

}  // namespace midas
