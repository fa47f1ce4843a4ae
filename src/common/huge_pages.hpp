#pragma once
// Asks the kernel to back a large block with huge pages (2 MB) where it can: a first load of a
// 100,000-state scenario touches some 100 MB that the process never had, and each 4 KB page costs
// a page fault (3 to 15 us on the development machine), 512 of them per huge page. Advice only:
// nothing changes where transparent huge pages are off, and the block is used as before.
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

}  // namespace midas
