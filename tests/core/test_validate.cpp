// Validation: every kind of bad shape is rejected with a message naming the place, valid shapes are
// accepted. Property tests compare against a brute-force O(n²) segment oracle written independently.
#include "test_util.hpp"

#include <doctest/doctest.h>
#include <matmesh/validate.hpp>

using namespace matmesh;
using namespace matmesh::test;

namespace {

// Independent oracle: a polygon is invalid when two non-adjacent edges come within eps of each other
// or an edge's far end point lies within eps of its neighbour (a fold back).
double segmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  auto o = [](Vec2 p, Vec2 q, Vec2 r) { return cross(q - p, r - p); };
  const double d1 = o(a, b, c), d2 = o(a, b, d), d3 = o(c, d, a), d4 = o(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0;
  return std::min({distanceToSegment(a, c, d), distanceToSegment(b, c, d), distanceToSegment(c, a, b),
                   distanceToSegment(d, a, b)});
}

bool oracleSimple(const std::vector<Vec2>& p, double eps) {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % n];
    for (size_t j = i + 1; j < n; ++j) {
      const Vec2 c = p[j], d = p[(j + 1) % n];
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent) {
        if (segmentDistance(a, b, c, d) <= eps) return false;
      } else if (j == i + 1) {
        if (distanceToSegment(a, c, d) <= eps || distanceToSegment(d, a, b) <= eps) return false;
      } else {
        if (distanceToSegment(b, c, d) <= eps || distanceToSegment(c, a, b) <= eps) return false;
      }
    }
  }
  return true;
}

}  // namespace

TEST_CASE("validate: good shapes pass, with arcs, holes and curves") {
  CHECK(firstError(normalize({rectangle({0, 0}, {4, 2}), {}})) == "");
  CHECK(firstError(normalize({rectangle({0, 0}, {10, 10}), {circle({5, 5}, 2), rectangle({1, 1}, {2, 2})}})) == "");
  // Tangent line-arc joins (a rounded slot) are not self-touching.
  const Loop slot{{Line{{0, 0}, {4, 0}}, Arc{{4, 1}, 1, {4, 0}, {4, 2}, true}, Line{{4, 2}, {0, 2}},
                   Arc{{0, 1}, 1, {0, 2}, {0, 0}, true}}};
  CHECK(firstError({slot, {}}) == "");
  // A glyph-like loop of Beziers.
  const Loop blob{{Nurbs::bezier({{0, 0}, {2, -1}, {4, 1}}), Nurbs::bezier({{4, 1}, {3, 4}, {0, 3}}), Line{{0, 3}, {0, 0}}}};
  CHECK(firstError({blob, {}}) == "");
  // A very sharp (but not zero) corner is legitimate.
  CHECK(firstError({polygon({{0, 0}, {10, 0}, {0, 1e-3}}), {}}) == "");
}

TEST_CASE("validate: each defect is rejected and named") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(firstError({polygon({{0, 0}, {1, nan}, {0, 1}}), {}}).find("not finite") != std::string::npos);
  Loop open = rectangle({0, 0}, {1, 1});
  std::get<Line>(open.elements[2]).b = {0.5, 1.0};
  CHECK(firstError({open, {}}).find("open loop") != std::string::npos);
  CHECK(firstError({polygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), {}}).find("self-intersecting") != std::string::npos);
  // A vertex touching another edge of the same loop.
  CHECK(firstError({polygon({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}), {}}).find("self-intersecting") != std::string::npos);
  // A spike folding back along its own edge.
  CHECK(firstError({polygon({{0, 0}, {4, 0}, {4, 2}, {4, 1}, {0, 1}}), {}}) != "");
  const std::string crossing =
      firstError({rectangle({0, 0}, {10, 10}), {circle({9.5, 5}, 1, false)}});
  CHECK(crossing.find("loops cross") != std::string::npos);
  CHECK(crossing.find("hole 1") != std::string::npos);
  CHECK(firstError({rectangle({0, 0}, {10, 10}), {circle({9, 5}, 1, false)}}).find("touch") != std::string::npos);
  CHECK(firstError({rectangle({0, 0}, {10, 10}), {circle({15, 5}, 1, false)}}).find("outside") != std::string::npos);
  CHECK(firstError({rectangle({0, 0}, {10, 10}), {rectangle({1, 1}, {5, 5}), rectangle({2, 2}, {3, 3})}})
            .find("inside hole 1") != std::string::npos);
  CHECK(firstError({rectangle({0, 0}, {10, 10}), {circle({3, 3}, 1), circle({4.5, 3}, 1)}}).find("cross") != std::string::npos);
  CHECK(firstError({rectangle({1e9, 1e9}, {1e9 + 1, 1e9 + 1}), {}}).find("too large") != std::string::npos);
  CHECK(firstError({rectangle({0, 0}, {1e-200, 1e-200}), {}}).find("too small") != std::string::npos);
  CHECK(firstError({rectangle({0, 0}, {1e200, 1e200}), {}}).find("too large") != std::string::npos);
  Loop bad_arc{{Arc{{0, 0}, 1, {1, 0}, {0, 2}, true}, Line{{0, 2}, {1, 0}}}};
  CHECK(firstError({bad_arc, {}}).find("not on its circle") != std::string::npos);
}

TEST_CASE("validate: tidy drops zero-length elements and closes tiny gaps") {
  Shape s{polygon({{0, 0}, {1, 0}, {1, 1e-13}, {1, 1}, {0, 1}}), {}};
  std::get<Line>(s.outer.elements[4]).b = {1e-9, 0};  // a gap of 1e-9 closes the loop
  const auto w = tidy(s);
  REQUIRE(w.size() == 1);
  CHECK(w[0].severity == Issue::Severity::Warning);
  CHECK(w[0].message().find("outer loop, element 2") != std::string::npos);
  CHECK(s.outer.elements.size() == 4);
  CHECK(firstError(s) == "");
}

TEST_CASE("validate: random polygons agree with a brute-force oracle (property)") {
  int simple = 0, rejected = 0;
  for (unsigned seed = 1; seed <= 600; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 100);
    std::uniform_int_distribution<int> un(3, 14);
    std::vector<Vec2> p;
    if (seed % 3 == 0) {
      p = randomStar(rng, un(rng), {50, 50}, 5, 50);
    } else {
      const int n = un(rng);
      for (int i = 0; i < n; ++i) p.push_back({u(rng), u(rng)});
    }
    if (p.size() < 3) continue;
    const double diag = [&] {
      Box b;
      for (Vec2 q : p) b.add(q);
      return b.diagonal();
    }();
    const bool expected = oracleSimple(p, 1e-6 * diag) && std::abs(polygon(p).signedArea()) > 0;
    CAPTURE(seed);
    const std::string err = firstError({polygon(p), {}});
    CHECK(err.empty() == expected);
    (expected ? simple : rejected)++;
  }
  CHECK(simple > 150);
  CHECK(rejected > 150);
}

TEST_CASE("validate: random plates with non-overlapping holes pass; a moved hole that overlaps fails") {
  for (unsigned seed = 1; seed <= 100; ++seed) {
    CAPTURE(seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    Shape s{rectangle({0, 0}, {100, 100}), {}};
    std::vector<std::pair<Vec2, double>> discs;
    for (int tries = 0; tries < 60; ++tries) {
      const Vec2 c{5 + 90 * u(rng), 5 + 90 * u(rng)};
      const double r = 0.5 + 3 * u(rng);
      bool free = c.x - r > 0.5 && c.y - r > 0.5 && c.x + r < 99.5 && c.y + r < 99.5;
      for (auto& [d, rd] : discs) free = free && distance(c, d) > r + rd + 0.1;
      if (!free) continue;
      discs.push_back({c, r});
      s.holes.push_back(seed % 2 ? circle(c, r, false) : regularPolygon(c, r, 6).reversed());
    }
    REQUIRE(discs.size() >= 2);
    CHECK(firstError(s) == "");
    // Move the last hole onto the first: they now overlap.
    const auto [c0, r0] = discs.front();
    s.holes.back() = circle(c0 + Vec2{r0, 0}, discs.back().second, false);
    CHECK(firstError(s) != "");
  }
}
