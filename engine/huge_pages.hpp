// Large arrays on transparent huge pages. At a million spheres the step walks ~1 GB in a
// dozen streams plus the partners' gathers: with 4 kB pages the translation misses cost
// ~8 % of the step (measured with THP forced on). Linux backs a region with 2 MB pages
// when it is advised so before its pages are first touched ("madvise" mode, the Debian
// default), so storage is reserved, advised, and only then filled.
#pragma once
#include <cstddef>
#include <iterator>
#include <vector>

namespace triax {

// Advises the 2 MB-aligned part of [p, p + bytes) to use huge pages if it is large enough
// to matter (a few MB); elsewhere (or if refused) a no-op.
void advise_huge_pages(void* p, size_t bytes);

// Storage for at least n elements, advised before the elements are moved in.
template <class T>
void reserve_huge(std::vector<T>& v, size_t n) {
  if (n <= v.capacity()) return;
  std::vector<T> fresh;
  fresh.reserve(n);
  advise_huge_pages(fresh.data(), fresh.capacity() * sizeof(T));
  fresh.insert(fresh.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  v.swap(fresh);
}

// Resizes v, whose content is dead, to n. It keeps its buffer when it can (fresh pages
// cost more than the writes); growing, it is freed first (no copy, no two buffers held)
// and takes a little more: a neighbour list grows by a few pairs at a time, and doubling
// would waste up to half of it.
template <class T>
void regrow(std::vector<T>& v, size_t n) {
  if (n > v.capacity()) {
    std::vector<T>().swap(v);
    reserve_huge(v, n + n / 64);
  }
  v.resize(n);
}

}  // namespace triax
