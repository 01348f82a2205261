// Transparent huge pages for the large arrays a stage fills once (the tracer's nodes, links and
// branches, the grids' cells, the medial axis's half-edges). Every fresh 4 KiB page costs a fault on
// first touch, several microseconds on a virtual machine; a 2 MiB page takes one. Measured on the
// plate of 10⁵ segments with square holes: 37,000 faults in computeMedialAxis without, 4,800 with
// (a fresh process), and 1.42 s against 1.0 s in the benchmark's forked runs. Linux grants them on
// request (madvise mode, the usual default); elsewhere, or where they are off, this does nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace matmesh {

/// Asks for huge pages over the whole 2 MiB pages within [p, p + bytes) not touched yet (pages already
/// in use keep theirs). Small blocks are left alone.
inline void adviseHugePages(const void* p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t kHuge = uintptr_t{2} << 20;
  if (bytes < 2 * kHuge) return;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// Reserves n elements of v and asks for huge pages over them.
template <class T> void reserveHuge(std::vector<T>& v, size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace matmesh
