#pragma once
// Large buffers are first touched page by page, and on the benchmark machine (a VM) a 4 KiB page fault costs
// ~25 us, a 2 MiB one ~1.8 ms (7 times less per byte): ask for transparent huge pages ("madvise" mode) for the
// aligned part of a fresh buffer before it is touched.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <sys/mman.h>

namespace hotm {

inline void adviseHuge(const void* p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(p) + huge - 1) & ~(huge - 1);
  const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(huge - 1);
  if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// Capacity for n elements, a fresh allocation advised as huge pages when it has to grow (contents kept).
template <class T>
void reserveHuge(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  std::vector<T> fresh;
  fresh.reserve(n);
  adviseHuge(fresh.data(), n * sizeof(T));
  fresh.assign(v.begin(), v.end());
  v.swap(fresh);
}

}  // namespace hotm
