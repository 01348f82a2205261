// Transparent huge pages for the large arrays a stage fills once (the tracer's nodes, links and
// branches, the grids' cells, the medial axis's half-edges). Every fresh 4 KiB page costs a fault on
// first touch, several microseconds on a virtual machine; a 2 MiB page takes one. Measured on the
// plate of 10⁵ segments with square holes: 37,000 faults in computeMedialAxis without, 4,800 with
// (a fresh process), and 1.42 s against 1.0 s in the benchmark's forked runs. In a forked process
// here, 4 MiB filled in 4 KiB pages takes 10 to 16 ms, in 2 MiB pages 0.4 ms; making the blocks of
// 1 to 4 MiB huge too (reserveHuge) takes the 10⁴ square plate from 3,565 faults to 2,414 (peak memory
// 19.9 to 21.1 MB, as a block's last page is whole). Linux grants them on request (madvise mode, the
// usual default); elsewhere, or where they are off, this does nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace matmesh {

constexpr size_t kHugePage = size_t{2} << 20;

/// Asks for huge pages over the whole 2 MiB pages within [p, p + bytes) not touched yet (pages already
/// in use keep theirs). Small blocks are left alone.
inline void adviseHugePages(const void* p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < 2 * kHugePage) return;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// Reserves at least n elements of v and asks for huge pages over them. From 1 MiB up the block is
/// sized to whole 2 MiB pages less glibc's header: glibc maps a block that large by itself (unless
/// its heap has room), and Linux aligns a mapping of whole 2 MiB pages to 2 MiB. Such a block's first
/// page, where the header was written before the request, is collapsed into a huge one at once
/// (Linux 6.1 on; elsewhere it stays in 4 KiB pages), and the others become huge pages when first
/// touched. A block from the heap gets the 2 MiB pages wholly inside it.
template <class T> void reserveHuge(std::vector<T>& v, size_t n) {
  constexpr size_t kHeader = 32;  // glibc: a block mapped in m bytes holds m - 32 (two size words, rounding)
  if (n * sizeof(T) < kHugePage / 2 || n <= v.capacity()) {
    v.reserve(n);
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
    return;
  }
  const size_t pages = (n * sizeof(T) + kHeader + kHugePage - 1) / kHugePage;
  v.reserve((pages * kHugePage - kHeader) / sizeof(T));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
#ifndef MADV_COLLAPSE
  constexpr int MADV_COLLAPSE = 25;
#endif
  const uintptr_t a = reinterpret_cast<uintptr_t>(v.data()), base = a & ~(kHugePage - 1);
  if (a - base > 2 * kHeader) return adviseHugePages(v.data(), v.capacity() * sizeof(T));
  madvise(reinterpret_cast<void*>(base), pages * kHugePage, MADV_HUGEPAGE);
  madvise(reinterpret_cast<void*>(base), kHugePage, MADV_COLLAPSE);
#endif
}

}  // namespace matmesh
