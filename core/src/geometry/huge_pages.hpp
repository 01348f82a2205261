// Transparent huge pages for the large arrays a stage looks up at random (the tracer's nodes, links and
// node hash, the grids' cells, the elements, the medial axis's branch points and half-edges). Every
// fresh 4 KiB page costs a fault on first touch, several microseconds on a virtual machine; a 2 MiB
// page takes one, and a TLB entry covers it. Measured on the plate of 10⁵ segments with square holes:
// 37,000 faults in computeMedialAxis without, 4,800 with (a fresh process), and 1.42 s against 1.0 s
// in the benchmark's forked runs. In a forked process here, 4 MiB filled in 4 KiB pages takes 10 to
// 16 ms, in 2 MiB pages 0.4 ms; making the blocks of 1 to 4 MiB huge too (reserveHuge) takes the 10⁴
// square plate from 3,565 faults to 2,414 (peak memory 19.9 to 21.1 MB, as a block's last page is
// whole). Linux grants them on request (madvise mode, the usual default); elsewhere, or where they are
// off, this does nothing.
//
// Arrays only filled and read in order (the branches as traced and their sides, a grid's entries) stay
// in 4 KiB pages: they gain nothing from the TLB's reach, and where a virtual machine hands free memory
// back to its host (virtio-balloon free page reporting, as here), a fresh huge page whose memory was
// handed back costs more than its 512 small pages. Measured here, first touching 1 GiB: in 2 MiB pages
// 1.5 to 2.1 s when the memory had been freed seconds before (as between the benchmark's runs), 0.1 to
// 0.3 s when just freed; in 4 KiB pages 0.41 to 0.54 s either way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace matmesh {

constexpr size_t kHugePage = size_t{2} << 20;
/// The size from which a block is worth huge pages of its own (reserveHuge, HugeAllocator).
constexpr size_t kLargeBlock = kHugePage / 2;
/// x rounded down and up to a multiple of kHugePage.
constexpr uintptr_t hugeFloor(uintptr_t x) { return x & ~(kHugePage - 1); }
constexpr uintptr_t hugeCeil(uintptr_t x) { return hugeFloor(x + kHugePage - 1); }

/// Asks for huge pages over the whole 2 MiB pages within [p, p + bytes) not touched yet (pages already
/// in use keep theirs). Small blocks are left alone.
inline void adviseHugePages(const void* p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < 2 * kHugePage) return;
  const uintptr_t begin = hugeCeil(reinterpret_cast<uintptr_t>(p));
  const uintptr_t end = hugeFloor(reinterpret_cast<uintptr_t>(p) + bytes);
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
  if (n * sizeof(T) < kLargeBlock || n <= v.capacity()) {
    v.reserve(n);
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
    return;
  }
  const size_t pages = hugeCeil(n * sizeof(T) + kHeader) / kHugePage;
  v.reserve((pages * kHugePage - kHeader) / sizeof(T));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
#ifndef MADV_COLLAPSE
  constexpr int MADV_COLLAPSE = 25;
#endif
  const uintptr_t a = reinterpret_cast<uintptr_t>(v.data()), base = hugeFloor(a);
  if (a - base > 2 * kHeader) return adviseHugePages(v.data(), v.capacity() * sizeof(T));
  madvise(reinterpret_cast<void*>(base), pages * kHugePage, MADV_HUGEPAGE);
  madvise(reinterpret_cast<void*>(base), kHugePage, MADV_COLLAPSE);
#endif
}

/// An allocator for the stage's own large arrays: a block from 1 MiB up is a mapping of its own in
/// whole 2 MiB pages, aligned to 2 MiB and asked for huge pages, so that it faults once per 2 MiB
/// wherever the process's heap stands. reserveHuge cannot promise that: glibc serves a block from its
/// heap below its mmap threshold, which rises up to 32 MiB once a large block was freed, and in a
/// forked process (the benchmark's runs, a server's workers) heap pages shared with the parent fault
/// once per 4 KiB when first written. Measured in forked runs, the faults in computeMedialAxis with the
/// tracer's, the grid's and the diagram's arrays in these blocks: 10⁵ square plate 13,215 to 11,162,
/// 10⁶ square plate 123,284 to 105,427, dense 10⁵ star 15,075 to 10,447; the polygon plate's are
/// nearly all in the MedialAxis's own arrays (std::vector, reserveHuge). Smaller blocks come from
/// operator new.
template <class T> struct HugeAllocator {
  using value_type = T;
  HugeAllocator() = default;
  template <class U> HugeAllocator(const HugeAllocator<U>&) {}

  static size_t mapped(size_t n) { return hugeCeil(n * sizeof(T)); }
  static bool large(size_t n) { return n * sizeof(T) >= kLargeBlock; }

  T* allocate(size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (large(n)) {
      // One 2 MiB page more than needed, then the unaligned head and the rest of the tail cut off.
      const size_t size = mapped(n);
      void* p = mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      const uintptr_t a = reinterpret_cast<uintptr_t>(p), begin = hugeCeil(a);
      if (begin > a) munmap(p, begin - a);
      munmap(reinterpret_cast<void*>(begin + size), a + kHugePage - begin);
      madvise(reinterpret_cast<void*>(begin), size, MADV_HUGEPAGE);
      return reinterpret_cast<T*>(begin);
    }
#endif
    return static_cast<T*>(::operator new(n * sizeof(T)));
  }
  void deallocate(T* p, size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (large(n)) {
      munmap(p, mapped(n));
      return;
    }
#endif
    ::operator delete(p);
  }
  template <class U> bool operator==(const HugeAllocator<U>&) const { return true; }
};

/// A vector of the stage's own (not handed out) in HugeAllocator's blocks.
template <class T> using HugeVector = std::vector<T, HugeAllocator<T>>;

}  // namespace matmesh
