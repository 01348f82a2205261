// HugeAllocator: large blocks are mappings of their own aligned to 2 MiB, small ones come from
// operator new, and vectors keep their contents across growth from one kind of block to the other.
#include "../../core/src/geometry/huge_pages.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <numeric>

using namespace matmesh;

TEST_CASE("huge pages: a vector grows from small blocks into aligned large ones and keeps its contents") {
  HugeVector<uint32_t> v;
  bool saw_small = false, saw_large = false;
  for (uint32_t i = 0; i < (3u << 20); ++i) {  // 12 MiB of values, by doubling
    const auto* before = v.data();
    v.push_back(i * 2654435761u);
    if (v.data() == before) continue;
    const bool large = v.capacity() * sizeof(uint32_t) >= kLargeBlock;
    if (large) CHECK(reinterpret_cast<uintptr_t>(v.data()) % kHugePage == 0);
    saw_small |= !large;
    saw_large |= large;
  }
  CHECK(saw_small);
  CHECK(saw_large);
  bool same = true;
  for (uint32_t i = 0; i < v.size(); ++i) same &= v[i] == i * 2654435761u;
  CHECK(same);
  // A copy, a shrink and a clear free their blocks through the same allocator.
  HugeVector<uint32_t> w = v;
  CHECK(std::accumulate(w.begin(), w.end(), uint64_t{0}) == std::accumulate(v.begin(), v.end(), uint64_t{0}));
  w.resize(1000);
  w.shrink_to_fit();
  CHECK(w.capacity() == 1000);
  CHECK(w[999] == 999u * 2654435761u);
  v.clear();
  v.shrink_to_fit();
  CHECK(v.capacity() == 0);
}

TEST_CASE("huge pages: a block just under and just over the threshold, and one of a few bytes") {
  HugeAllocator<char> a;
  for (const size_t n :
       {size_t{1}, kLargeBlock - 1, kLargeBlock, kHugePage, kHugePage + 1, 3 * kHugePage - 7}) {
    char* p = a.allocate(n);
    REQUIRE(p != nullptr);
    p[n - 1] = 2;  // the last byte is writable
    p[0] = 1;
    CHECK(p[n - 1] == (n == 1 ? 1 : 2));
    if (n >= kLargeBlock) CHECK(reinterpret_cast<uintptr_t>(p) % kHugePage == 0);
    a.deallocate(p, n);
  }
}
