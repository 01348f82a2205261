// DiscHull against the swept discs themselves: the hull of two discs is the union of the discs whose
// centre and radius are interpolated linearly between them, and the gap of a point to that union,
// min over t of |p - c(t)| - r(t), is convex in t (and, for a segment, jointly in t and the segment's
// parameter), so nested ternary searches find it exactly.
#include "../../core/src/geometry/disc_hull.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace matmesh;

namespace {

template <class F> double minimize(F&& f) {
  double lo = 0, hi = 1;
  for (int i = 0; i < 100; ++i) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    if (f(a) < f(b)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  return f((lo + hi) / 2);
}

struct Swept {
  Vec2 ca, cb;
  double ra, rb;
  double gap(Vec2 p) const {
    return minimize([&](double t) { return distance(p, ca + t * (cb - ca)) - (ra + t * (rb - ra)); });
  }
  double gap(Vec2 p, Vec2 q) const {
    return minimize([&](double s) { return gap(p + s * (q - p)); });
  }
};

}  // namespace

TEST_CASE("the hull of two discs is the region their interpolated discs sweep") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.0, 1.0);
  int inside = 0, outside = 0;
  for (int k = 0; k < 3000; ++k) {
    Swept s{{u(rng), u(rng)}, {u(rng), u(rng)}, 0.6 * w(rng), 0.6 * w(rng)};
    if (k % 5 == 0) s.rb = s.ra;                      // a capsule
    if (k % 7 == 0) s.rb = 0.0;                       // a cone to a point
    if (k % 11 == 0) s.cb = s.ca + 1e-3 * (s.cb - s.ca);  // one disc (nearly) inside the other
    if (k % 13 == 0) s.rb = s.ra + 0.999 * distance(s.ca, s.cb);  // nearly internally tangent
    const DiscHull hull(s.ca, s.ra, s.cb, s.rb);
    const Vec2 p{1.5 * u(rng), 1.5 * u(rng)};
    const Vec2 q = k % 3 == 0 ? p : p + 0.5 * Vec2{u(rng), u(rng)};
    const double gap = s.gap(p, q);
    if (std::abs(gap) < 1e-9) continue;  // on the boundary: either answer is right
    CAPTURE(k);
    CHECK(hull.meetsSegment(p, q) == (gap < 0));
    if (p == q) {
      CHECK(hull.containsPoint(p) == (gap < 0));
    } else {
      const double g = s.gap(p);
      if (std::abs(g) > 1e-9) CHECK(hull.containsPoint(p) == (g < 0));
    }
    (gap < 0 ? inside : outside) += 1;
  }
  // Both answers are exercised, each often.
  CHECK(inside > 300);
  CHECK(outside > 300);
}
