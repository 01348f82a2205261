// A hint to start loading a cache line that a loop will read a few iterations on. The passes over a large
// medial axis look points, branches and elements up by index, in an order unrelated to memory: one cache
// miss each, which, issued ahead, overlap instead of following one another. Private to the core.
#pragma once

namespace matmesh {

inline void prefetch(const void* p) {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

// How many iterations ahead the passes prefetch: enough for a miss to DRAM to complete while the
// iterations between do their work.
constexpr int kPrefetchAhead = 16;

}  // namespace matmesh
