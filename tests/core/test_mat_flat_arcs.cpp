// Nearly straight arcs (issue 19, item 5): the radius function along the medial axis of shapes with an
// arc of radius 10 to 10⁶ times the shape's diagonal, against the distance to the boundary by brute force
// (each arc densely sampled, the nearest sample refined by golden-section search). The conic of a flat arc
// and a point or a small circle is written about the focus it wraps round; about the arc's far centre r
// lost digits as the radius squared. The bound is 1e-9 of the diagonal: an arc of radius R given by its
// centre and radius in doubles is itself known to only about 1e-16 R, 2e-10 of the diagonal at 10⁶
// diagonals, and the oracle's own distance (|x - c| against R) rounds alike.
#include <matmesh/mat.hpp>
#include <matmesh/mat_sample.hpp>

#include "test_util.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

using namespace matmesh;

namespace {

double arcDistance(const Arc& a, Vec2 p) {
  constexpr int kSamples = 512;
  auto d = [&](double t) { return distance(p, a.at(t)); };
  int best = 0;
  double nearest = d(0);
  for (int k = 1; k <= kSamples; ++k) {
    const double dk = d(double(k) / kSamples);
    if (dk < nearest) {
      nearest = dk;
      best = k;
    }
  }
  // The distance along an arc has one minimum between the neighbours of the nearest sample.
  double lo = std::max(0, best - 1) / double(kSamples), hi = std::min(kSamples, best + 1) / double(kSamples);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 60; ++it) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    if (d(m1) < d(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({nearest, d(lo), d(hi)});
}

double boundaryDistance(const Shape& s, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  auto visit = [&](const Loop& l) {
    for (const Element& e : l.elements) {
      if (const Arc* a = std::get_if<Arc>(&e)) {
        best = std::min(best, arcDistance(*a, p));
      } else {
        best = std::min(best, distanceTo(e, p));
      }
    }
  };
  visit(s.outer);
  for (const Loop& h : s.holes) visit(h);
  return best;
}

// The largest |r - distance to the boundary| over every branch's samples (as `matmesh mat` writes them)
// and 16 more points along it, relative to the diagonal.
double radiusError(const Shape& s, const MedialAxis& m) {
  const double diag = s.boundingBox().diagonal();
  double worst = 0.0;
  for (int i = 0; i < static_cast<int>(m.branches.size()); ++i) {
    const MaBranch& b = m.branches[i];
    auto check = [&](Vec2 x, double r) { worst = std::max(worst, std::abs(r - boundaryDistance(s, x)) / diag); };
    for (const auto& p : sampleBranch(m, i, kMatSampleTolerance * diag)) check({p.x, p.y}, p.z);
    for (int k = 1; k < 16; ++k) check(b.pointAt(k / 16.0), b.radiusAt(k / 16.0));
  }
  return worst;
}

// The bulge of an arc of radius R over a chord of length 2 c (negative: clockwise), and its sagitta.
double bulge(double R, double c = 1) { return std::tan(std::asin(c / R) / 2); }
double sagitta(double R, double c = 1) { return c * c / (R + std::sqrt(R * R - c * c)); }

Loop triangleHole(Vec2 apex) {
  return test::polygon({apex, apex + Vec2{-0.1, -0.1}, apex + Vec2{0.1, -0.1}}).reversed();
}

struct FlatCase {
  std::string name;
  Shape shape;
};

// The 2 x 1 rectangle about the origin with its top edge bent into an arc of radius R.
std::vector<FlatCase> flatCases(double R) {
  const Vec2 tr{1, 0.5}, tl{-1, 0.5}, bl{-1, -0.5}, br{1, -0.5};
  const double s = sagitta(R);
  const Arc concave = Arc::fromBulge(tr, tl, -bulge(R)), convex = Arc::fromBulge(tr, tl, bulge(R));
  auto box = [&](const Arc& top) { return Loop{{Line{bl, br}, Line{br, tr}, top, Line{tl, bl}}}; };
  const Loop both{{Arc::fromBulge(bl, br, bulge(R)), Line{br, tr}, concave, Line{tl, bl}}};
  const Loop kinked{{Line{bl, br}, Line{br, tr}, Arc::fromBulge(tr, {0, 0.5}, -bulge(R, 0.5)), Line{{0, 0.5}, tl},
                     Line{tl, bl}}};
  auto twoArcs = [&](double left_bulge) {
    return Loop{{Line{bl, br}, Line{br, tr}, Arc::fromBulge(tr, {0, 0.5}, -bulge(R, 0.5)),
                 Arc::fromBulge({0, 0.5}, tl, left_bulge), Line{tl, bl}}};
  };
  const Loop under_right = triangleHole({0.5, 0.5 - sagitta(R, 0.5) - 0.001});
  return {
      {"top of two concave flat arcs at a small kink, a triangle's apex 0.001 below one",
       {twoArcs(-bulge(R, 0.5)), {under_right}}},
      {"top of a concave and a convex flat arc joined tangentially, a triangle's apex 0.001 below",
       {twoArcs(bulge(R, 0.5)), {under_right}}},
      {"concave top, a triangle's apex 0.001 below it", {box(concave), {triangleHole({0, 0.5 - s - 0.001})}}},
      {"convex top, a triangle's apex 0.001 below its chord", {box(convex), {triangleHole({0, 0.499})}}},
      {"concave top over a convex bottom, a round hole 0.002 below the top",
       {both, {test::circle({0.3, 0.5 - s - 0.052}, 0.05, false)}}},
      {"top of a flat arc and a line at a small kink, a square hole below",
       {kinked, {test::rectangle({-0.4, -0.2}, {0.4, 0.3}).reversed()}}},
  };
}

}  // namespace

TEST_CASE("mat flat arcs: r is the distance to the boundary for arcs of 10 to 1e6 diagonals") {
  for (double f : {10.0, 1e2, 1e3, 1e4, 1e5, 1e6}) {
    const double R = f * std::sqrt(5.0);
    for (const auto& c : flatCases(R)) {
      CAPTURE(f);
      CAPTURE(c.name);
      REQUIRE(test::firstError(c.shape) == "");
      const MedialAxis m = computeMedialAxis(c.shape);
      REQUIRE(test::axisProblems(m) == "");
      const double err = radiusError(c.shape, m);
      MESSAGE("R = " << f << " diagonals, " << c.name << ": r off by " << err << " of the diagonal");
      CHECK(err <= 1e-9);
      // Linear in R, as the data's own rounding, not quadratic.
      CHECK(err <= 2e-15 * f + 1e-13);
    }
  }
}

TEST_CASE("mat flat arcs: the survey's rectangle under an arc of radius 20,000 (radius_error_flat_arc.svg)") {
  // At main 681bec9 its samples' r was off the distance by 2.8e-5 of the diagonal, 12 % of r, on the
  // hyperbola of the arc and the triangle's apex, then written about the arc's centre.
  const pipeline::Result loaded =
      test::prepareFile(std::string(MATMESH_TEST_DATA) + "/repros/radius_error_flat_arc.svg");
  REQUIRE(loaded.regions.size() == 1);
  const Shape& shape = loaded.regions[0].shape;
  int arcs = 0;
  for (const Element& e : shape.outer.elements) arcs += std::holds_alternative<Arc>(e);
  REQUIRE(arcs == 1);
  const MedialAxis m = computeMedialAxis(shape);
  REQUIRE(test::axisProblems(m) == "");
  CHECK(radiusError(shape, m) <= 1e-11);
}
