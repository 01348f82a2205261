// Bisectors and equidistant points of MAT sites (mat/sites.hpp), checked by brute force: every sampled
// bisector point is equidistant from its two sites at the radius function's value, and the triple
// solver finds a known equidistant point of three sites built tangent to a random disc.
#include "../../core/src/mat/sites.hpp"

#include <doctest/doctest.h>

#include <random>
#include <sstream>

using namespace matmesh;
using matmesh::mat::Site;

namespace {

// A random site touching the disc (x0, r0) at direction u, with the disc on its material side.
Site tangentSite(std::mt19937& rng, int kind, Vec2 x0, double r0) {
  std::uniform_real_distribution<double> ua(0, 2 * kPi), ur(0.2, 3.0);
  const double a = ua(rng);
  const Vec2 u{std::cos(a), std::sin(a)};
  switch (kind) {
    case 0: return Site::point(x0 + r0 * u);
    case 1: return {Site::Kind::Line, x0 + r0 * u, -u, 0.0, 1};
    case 2: {
      const double R = ur(rng);
      return Site::circle(x0 + (r0 + R) * u, R, 1);
    }
    default: {
      const double R = r0 + ur(rng);
      return Site::circle(x0 + (R - r0) * u, R, -1);
    }
  }
}

Site randomSite(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> u(-2, 2), ur(0.1, 2.0);
  const Vec2 p{u(rng), u(rng)};
  switch (kind) {
    case 0: return Site::point(p);
    case 1: return Site::line(p, p + Vec2{u(rng), u(rng)});
    default: return Site::circle(p, ur(rng), kind == 2 ? 1 : -1);
  }
}

std::string describe(const Site& s) {
  std::ostringstream os;
  os << "site kind " << static_cast<int>(s.kind) << " p (" << s.p.x << ", " << s.p.y << ") n (" << s.n.x << ", "
     << s.n.y << ") R " << s.radius << " sigma " << s.sigma;
  return os.str();
}

}  // namespace

TEST_CASE("mat sites: bisector points are equidistant at r(t) for every pair of site kinds") {
  const unsigned seed = 20240601;
  std::mt19937 rng(seed);
  int checked = 0, curves = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Site a = randomSite(rng, trial % 4), b = randomSite(rng, (trial / 4) % 4);
    const auto bis = mat::bisector(a, b, 1e-12);
    if (!bis.ok) continue;
    ++curves;
    for (int k = 0; k < 64; ++k) {
      const double t = bis.curve.kind == MaCurve::Kind::Line ? -5 + 10.0 * k / 63 : -kPi + 2 * kPi * k / 64;
      if (bis.curve.kind != MaCurve::Kind::Line && !(bis.curve.rho(t) > 0)) continue;
      const Vec2 x = bis.curve.at(t);
      const double r = bis.r(bis.curve, t);
      if (norm(x) > 100 || r < 0) continue;
      ++checked;
      const double tol = 1e-9 * (1 + r);
      if (std::abs(a.dist(x) - r) > tol || std::abs(b.dist(x) - r) > tol) {
        FAIL("seed " << seed << " trial " << trial << ": " << describe(a) << " / " << describe(b) << " at t " << t
                     << ": r " << r << " distances " << a.dist(x) << ", " << b.dist(x));
      }
    }
  }
  CHECK(curves > 2000);
  CHECK(checked > 50000);
}

TEST_CASE("mat sites: the triple solver finds the centre of a disc touching three random sites") {
  const unsigned seed = 777;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), ur(0.1, 1.5);
  int found = 0, trials = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const Vec2 x0{u(rng), u(rng)};
    const double r0 = ur(rng);
    const Site s[3] = {tangentSite(rng, trial % 4, x0, r0), tangentSite(rng, (trial / 4) % 4, x0, r0),
                       tangentSite(rng, (trial / 16) % 4, x0, r0)};
    std::array<mat::Equidistant, 4> out;
    const int n = mat::equidistant(s[0], s[1], s[2], 1e-12, out);
    ++trials;
    bool hit = false;
    for (int i = 0; i < n; ++i) {
      const double tol = 1e-7 * (1 + out[i].r);
      for (const auto& t : s) {
        if (std::abs(t.dist(out[i].x) - out[i].r) > tol) {
          FAIL("seed " << seed << " trial " << trial << ": solution (" << out[i].x.x << ", " << out[i].x.y << ") r "
                       << out[i].r << " is at distance " << t.dist(out[i].x) << " from " << describe(t));
        }
      }
      hit = hit || (distance(out[i].x, x0) < 1e-6 && std::abs(out[i].r - r0) < 1e-6);
    }
    // Near-degenerate triples (three sites almost touching at one point) may lose the root; count them.
    found += hit;
    if (!hit) MESSAGE("seed " << seed << " trial " << trial << ": centre not found among " << n << " solutions");
  }
  CHECK(found >= trials - trials / 200);
}

TEST_CASE("mat sites: a reflex vertex on its own line uses the normal there") {
  // Material above y = 0 and below y = 2; a reflex vertex at the origin lies on the first line.
  const Site v = Site::point({0, 0});
  const Site bottom{Site::Kind::Line, {0, 0}, {0, 1}, 0.0, 1};
  const Site top{Site::Kind::Line, {5, 2}, {0, -1}, 0.0, 1};
  std::array<mat::Equidistant, 4> out;
  REQUIRE(mat::equidistant(v, bottom, top, 1e-12, out) == 1);
  CHECK(out[0].x.x == doctest::Approx(0.0));
  CHECK(out[0].x.y == doctest::Approx(1.0));
  CHECK(out[0].r == doctest::Approx(1.0));

  const auto normal = mat::bisector(v, bottom, 1e-12);
  REQUIRE(normal.ok);
  CHECK(normal.curve.kind == MaCurve::Kind::Line);
  CHECK(normal.curve.at(0.5).y == doctest::Approx(0.5));
  CHECK(normal.r(normal.curve, 0.5) == doctest::Approx(0.5));
}

TEST_CASE("mat sites: bisector kinds follow the element pair") {
  const Site p = Site::point({0, 0}), q = Site::point({2, 0});
  const Site line{Site::Kind::Line, {0, -1}, {0, 1}, 0.0, 1};
  const Site hole = Site::circle({5, 0}, 1.0, 1), hole2 = Site::circle({0, 5}, 2.0, 1);
  const Site outer = Site::circle({0, 0}, 10.0, -1), inner = Site::circle({0, 0}, 4.0, 1);
  CHECK(mat::bisector(p, q, 1e-12).curve.kind == MaCurve::Kind::Line);
  CHECK(mat::bisector(p, line, 1e-12).curve.kind == MaCurve::Kind::Parabola);
  CHECK(mat::bisector(hole, line, 1e-12).curve.kind == MaCurve::Kind::Parabola);
  CHECK(mat::bisector(p, hole, 1e-12).curve.kind == MaCurve::Kind::Hyperbola);
  CHECK(mat::bisector(hole, hole2, 1e-12).curve.kind == MaCurve::Kind::Hyperbola);
  CHECK(mat::bisector(hole, outer, 1e-12).curve.kind == MaCurve::Kind::Ellipse);
  const auto annulus = mat::bisector(inner, outer, 1e-12);
  REQUIRE(annulus.ok);
  CHECK(annulus.curve.kind == MaCurve::Kind::Circle);
  CHECK(annulus.curve.rho(1.0) == doctest::Approx(7.0));
  CHECK(annulus.r(annulus.curve, 1.0) == doctest::Approx(3.0));
  // Two lines facing the same way never agree; antiparallel ones meet midway at constant r.
  const Site same{Site::Kind::Line, {0, 3}, {0, 1}, 0.0, 1}, facing{Site::Kind::Line, {0, 3}, {0, -1}, 0.0, 1};
  CHECK_FALSE(mat::bisector(line, same, 1e-12).ok);
  const auto corridor = mat::bisector(line, facing, 1e-12);
  REQUIRE(corridor.ok);
  CHECK(corridor.curve.at(7.0).y == doctest::Approx(1.0));
  CHECK(corridor.r(corridor.curve, 7.0) == doctest::Approx(2.0));
}

TEST_CASE("mat sites: a conic is written about the centre nearer its branch (focusSite)") {
  const double reach = 2.0;  // the shape's diagonal
  const Site point = Site::point({0, 0});
  const Site flat_concave = Site::circle({0, 2e4}, 2e4 - 0.001, 1), flat_convex = Site::circle({0, -2e4}, 2e4, -1);
  const Site fillet = Site::circle({0, 0.5}, 0.1, -1), hole = Site::circle({0, -0.5}, 0.05, 1);
  const Site small_hole = Site::circle({1, 0}, 0.01, 1);
  // A nearly straight arc's far centre never: the point or the small circle.
  CHECK(&mat::focusSite(flat_concave, point, reach) == &point);
  CHECK(&mat::focusSite(point, flat_concave, reach) == &point);
  CHECK(&mat::focusSite(flat_convex, point, reach) == &point);
  CHECK(&mat::focusSite(flat_concave, hole, reach) == &hole);
  CHECK(&mat::focusSite(flat_convex, hole, reach) == &hole);
  // A small convex arc, about whose centre its branch ends, before a point or a hole.
  CHECK(&mat::focusSite(point, fillet, reach) == &fillet);
  CHECK(&mat::focusSite(hole, fillet, reach) == &fillet);
  // The smaller of two concave ones.
  CHECK(&mat::focusSite(hole, small_hole, reach) == &small_hole);
}
