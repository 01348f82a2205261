// Fuzz target for the medial axis itself: the bytes are a shape, which the preparation stage screens as
// it screens a file's, and every valid shape must give a consistent axis (or an error naming the place).
// Layout: one byte of flags, then per loop a count byte and per vertex three signed bytes (x, y on a
// coarse grid, which makes collinear, parallel and co-circular configurations common, and a bulge:
// 0 a line, else an arc). Loop 0 is the outer loop, the others holes.
#include "fuzz_pipeline.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace matmesh;
  if (size < 2) return 0;
  const bool arcs = data[0] & 1;
  const double scale = (data[0] & 2) ? 1e6 : 1.0;
  size_t at = 1;
  std::vector<Loop> loops;
  while (at < size && loops.size() < 4) {
    const size_t n = 3 + data[at++] % 30;
    Loop l;
    std::vector<Vec2> p;
    std::vector<double> bulge;
    for (size_t i = 0; i < n && at + 2 < size; ++i, at += 3) {
      p.push_back(scale * Vec2{static_cast<int8_t>(data[at]), static_cast<int8_t>(data[at + 1])});
      bulge.push_back(arcs ? static_cast<int8_t>(data[at + 2]) / 128.0 : 0.0);
    }
    if (p.size() < 3) break;
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2 a = p[i], b = p[(i + 1) % p.size()];
      if (bulge[i] == 0) {
        l.elements.push_back(Line{a, b});
      } else {
        l.elements.push_back(Arc::fromBulge(a, b, bulge[i]));
      }
    }
    loops.push_back(std::move(l));
  }
  if (loops.empty()) return 0;
  io::Drawing d;
  d.regions.push_back(Shape{loops[0], {loops.begin() + 1, loops.end()}});
  exercisePipeline(std::move(d));
  return 0;
}
