// The medial axis transform (mat.hpp) on shapes whose axis is known in closed form.
#include <doctest/doctest.h>

#include <matmesh/mat.hpp>
#include <sstream>

#include "test_util.hpp"

using namespace matmesh;

namespace {

int count(const MedialAxis& m, BranchPoint::Kind k) {
  int n = 0;
  for (const auto& p : m.branch_points) n += p.kind == k;
  return n;
}

int medialBranches(const MedialAxis& m) {
  int n = 0;
  for (const auto& b : m.branches) n += !b.voronoi_edge;
  return n;
}

}  // namespace

TEST_CASE("mat: a square has four corner branches meeting in one final point at its centre") {
  Shape s{test::rectangle({0, 0}, {2, 2}), {}};
  const MedialAxis m = computeMedialAxis(s, {.threshold_angle_deg = 180});
  INFO(m);
  REQUIRE(test::axisProblems(m) == "");
  CHECK(count(m, BranchPoint::Kind::Final) == 1);
  CHECK(count(m, BranchPoint::Kind::ConvexVertex) == 4);
  CHECK(medialBranches(m) == 4);
  REQUIRE(m.stages.size() == 1);
  CHECK(m.stages[0].h == doctest::Approx(1.0));
}

// Tolerances are relative to the diagonal: the same shape scaled by powers of two (exact) has the same
// axis scaled, from 2^-30 to 2^30 (a mix of units in a solver's degeneracy test once broke it from 2^6
// up on integer coordinates of 1e6).
TEST_CASE("mat: a random star scaled by 2^-30 to 2^30 has the same axis, scaled") {
  std::mt19937 rng(1);
  std::vector<Vec2> p = test::randomStar(rng, 200, {0, 0}, 0.3, 1.0);
  for (auto& v : p) v = Vec2{std::round(v.x * 1e6), std::round(v.y * 1e6)};
  const MedialAxis ref = computeMedialAxis(Shape{test::polygon(p), {}});
  REQUIRE(test::axisProblems(ref) == "");
  for (int e = -30; e <= 30; e += 6) {
    std::vector<Vec2> q = p;
    for (auto& v : q) v = std::ldexp(1.0, e) * v;
    const MedialAxis m = computeMedialAxis(Shape{test::polygon(q), {}});
    INFO("scale 2^" << e);
    REQUIRE(test::axisProblems(m) == "");
    REQUIRE(m.branch_points.size() == ref.branch_points.size());
    for (size_t i = 0; i < m.branch_points.size(); ++i) {
      CHECK(distance(m.branch_points[i].position, std::ldexp(1.0, e) * ref.branch_points[i].position) <=
            1e-9 * std::ldexp(1.0, e) * 2e6);
    }
  }
}

TEST_CASE("mat: a shape and its normalised form have the same axis, element for element") {
  // computeMedialAxis reads each loop in the orientation normalize gives it, without a copy: every
  // combination of an outer loop and holes given either way round must give the normalised axis.
  const Loop outer = test::regularPolygon({0, 0}, 10, 7);
  const std::vector<Loop> holes = {test::rectangle({-4, -2}, {-1, 1}), test::circle({3, 2}, 1.5),
                                   test::regularPolygon({2, -4}, 1.5, 5, 0.3)};
  Shape normal{outer, {}};
  for (const Loop& h : holes) normal.holes.push_back(h.signedArea() > 0 ? h.reversed() : h);
  const MedialAxis expected = computeMedialAxis(normal);
  REQUIRE(test::axisProblems(expected).empty());
  for (int flips = 1; flips < 16; ++flips) {
    Shape s = normal;
    if (flips & 1) s.outer = s.outer.reversed();
    for (int h = 0; h < 3; ++h) {
      if (flips & (2 << h)) s.holes[h] = s.holes[h].reversed();
    }
    CAPTURE(flips);
    const MedialAxis m = computeMedialAxis(s);
    CHECK(m == expected);
  }
}

// The invariant checker is what keeps a wrong axis from leaving computeMedialAxis silently: each kind
// of damage to a correct axis is reported.
TEST_CASE("mat: checkMedialAxis reports a damaged axis") {
  Loop hole = test::rectangle({1, 1}, {2, 2});
  Shape s{test::rectangle({0, 0}, {3, 3}), {hole}};
  const MedialAxis good = computeMedialAxis(s, {.threshold_angle_deg = 180});
  REQUIRE(test::axisProblems(good) == "");
  auto reports = [](const MedialAxis& m, const std::string& what) {
    for (const auto& p : checkMedialAxis(m)) {
      if (p.find(what) != std::string::npos) return true;
    }
    return false;
  };
  // The first branch half-edge: regions of elements 0.. come first.
  const int b = static_cast<int>(good.elements.size());
  REQUIRE(good.half_edges[b].kind == HalfEdge::Kind::Branch);
  {
    MedialAxis m = good;
    std::swap(m.half_edges[b].next, m.half_edges[b + 1].next);
    CHECK(reports(m, "next/prev"));
  }
  {
    // A point listing a branch that does not end there.
    MedialAxis m = good;
    const int at = m.branches[0].start;
    int k = 0;
    while (m.branches[k].start == at || m.branches[k].end == at) ++k;
    m.branch_points[at].branches.push_back(k);
    CHECK(reports(
        m, "branch point " + std::to_string(at) + ": branch " + std::to_string(k) + " does not end here"));
  }
  {
    MedialAxis m = good;
    m.half_edges[0].region = 1;
    CHECK(reports(m, "element half-edge of another region"));
  }
  {
    // A second element half-edge in region r, where a branch half-edge of r was.
    MedialAxis m = good;
    HalfEdge& h = m.half_edges[b];
    h.kind = HalfEdge::Kind::Element;
    h.index = h.region;
    h.twin = -1;
    CHECK(reports(m, "region " + std::to_string(h.region) + ": two element half-edges"));
  }
  {
    MedialAxis m = good;
    m.branch_points[m.branches[0].end].position += Vec2{0.25, 0.0};
    CHECK(!checkMedialAxis(m).empty());
  }
}

// A node of more elements than fit the tracer's word of flags per node (31) keeps them in a list.
TEST_CASE("mat: a regular 40-gon's axis meets in one point of all 40 sides") {
  const Shape s{test::regularPolygon({0.5, -1}, 2, 40, 0.1), {}};
  const MedialAxis m = computeMedialAxis(s, {.threshold_angle_deg = 180});
  REQUIRE(test::axisProblems(m) == "");
  int centre = -1;
  for (size_t i = 0; i < m.branch_points.size(); ++i) {
    if (m.branch_points[i].kind == BranchPoint::Kind::Final) centre = static_cast<int>(i);
  }
  REQUIRE(centre >= 0);
  CHECK(count(m, BranchPoint::Kind::Final) == 1);
  CHECK(m.branch_points[centre].elements.size() == 40);
  CHECK(m.branch_points[centre].branches.size() == 40);
  CHECK(medialBranches(m) == 40);
}

// Issue 19, item 4: every branch from a vertex of a regular polygon ends at its centre, which is
// computed again from each three consecutive sides, farther apart than near() as n grows. Those
// positions are found as the known vertex (the tracer's vertexOfThree) and its disc, holding every
// side, is not searched again by each of the n branches.
TEST_CASE("mat: a regular 20,000-gon's axis is n branches into points at its centre holding all sides") {
  const int n = 20000;
  const Shape s{test::regularPolygon({0, 0}, 1, n), {}};
  const MedialAxis m = computeMedialAxis(s, {.threshold_angle_deg = 180});
  REQUIRE(test::axisProblems(m) == "");
  const double apothem = std::cos(kPi / n);
  std::vector<bool> at_centre(m.elements.size(), false);
  int interior = 0;
  for (const BranchPoint& p : m.branch_points) {
    if (p.kind == BranchPoint::Kind::ConvexVertex) continue;
    ++interior;
    CHECK(norm(p.position) <= 1e-6);
    CHECK(p.h == doctest::Approx(apothem).epsilon(1e-7));
    for (int e : p.elements) at_centre[e] = true;
  }
  CHECK(interior >= 1);
  CHECK(std::count(at_centre.begin(), at_centre.end(), true) == n);
  CHECK(count(m, BranchPoint::Kind::ConvexVertex) == n);
  CHECK(medialBranches(m) >= n);
}
