// The shape model: areas, orientation, containment, and sorting loose loops into regions.
#include "test_util.hpp"

#include <doctest/doctest.h>

using namespace matmesh;
using namespace matmesh::test;

TEST_CASE("shape: areas of polygons, circles and rounded shapes are exact") {
  CHECK(rectangle({0, 0}, {4, 2}).signedArea() == doctest::Approx(8));
  CHECK(rectangle({0, 0}, {4, 2}).reversed().signedArea() == doctest::Approx(-8));
  CHECK(circle({5, 5}, 2).signedArea() == doctest::Approx(4 * kPi));
  CHECK(circle({5, 5}, 2, false).signedArea() == doctest::Approx(-4 * kPi));
  // A stadium: two half discs and a rectangle.
  Loop stadium{{Line{{0, 0}, {4, 0}}, Arc::fromAngles({4, 1}, 1, -kPi / 2, kPi), Line{{4, 2}, {0, 2}},
                Arc::fromAngles({0, 1}, 1, kPi / 2, kPi)}};
  stadium.elements[2] = Line{std::get<Arc>(stadium.elements[1]).end, {0, 2}};
  CHECK(stadium.signedArea() == doctest::Approx(8 + kPi));
  CHECK(stadium.perimeter() == doctest::Approx(8 + 2 * kPi));
  const Shape s{rectangle({0, 0}, {10, 10}), {circle({5, 5}, 1, false), rectangle({1, 1}, {2, 3})}};
  CHECK(s.area() == doctest::Approx(100 - kPi - 2));
}

TEST_CASE("shape: winding numbers and containment with arcs and holes") {
  const Loop c = circle({0, 0}, 1);
  CHECK(windingNumber(c, {0, 0}) == 1);
  CHECK(windingNumber(c, {0.99, 0}) == 1);
  CHECK(windingNumber(c, {1.01, 0}) == 0);
  CHECK(windingNumber(circle({0, 0}, 1, false), {0.5, 0.5}) == -1);
  // A half disc: the bulge side of the arc's chord.
  const Loop half{{Arc::fromAngles({0, 0}, 1, 0, kPi), Line{{-1, 0}, {1, 0}}}};
  CHECK(windingNumber(half, {0, 0.9}) == 1);
  CHECK(windingNumber(half, {0, -0.1}) == 0);
  const Shape s = normalize({rectangle({0, 0}, {10, 10}), {circle({5, 5}, 2)}});
  CHECK(s.contains({1, 1}));
  CHECK_FALSE(s.contains({5, 5}));
  CHECK(s.contains({7, 5}));  // on the hole's boundary counts as inside
  CHECK_FALSE(s.contains({11, 5}));
  CHECK(s.holes[0].signedArea() < 0);
}

TEST_CASE("shape: even-odd regions from nested loops, in left-to-right order") {
  // Two letters side by side: an 'O' (ring) and, to its left, a square with a square island in its hole.
  std::vector<Loop> loops{circle({10, 0}, 3), circle({10, 0}, 2), rectangle({-4, -4}, {4, 4}),
                          rectangle({-3, -3}, {3, 3}), rectangle({-1, -1}, {1, 1})};
  const auto regions = assembleRegions(loops, FillRule::EvenOdd);
  REQUIRE(regions.size() == 3);
  CHECK(regions[0].area() == doctest::Approx(64 - 36));
  CHECK(regions[0].holes.size() == 1);
  CHECK(regions[1].area() == doctest::Approx(4));  // the island
  CHECK(regions[2].area() == doctest::Approx(5 * kPi));
  CHECK(regions[2].outer.signedArea() > 0);
  CHECK(regions[2].holes[0].signedArea() < 0);
}

TEST_CASE("shape: non-zero fill rule follows the drawn orientation") {
  // Same orientation: the inner loop does not make a hole under non-zero.
  const auto same = assembleRegions({circle({0, 0}, 3), circle({0, 0}, 2)}, FillRule::NonZero);
  REQUIRE(same.size() == 1);
  CHECK(same[0].holes.empty());
  CHECK(same[0].area() == doctest::Approx(9 * kPi));
  const auto opposite = assembleRegions({circle({0, 0}, 3), circle({0, 0}, 2, false)}, FillRule::NonZero);
  REQUIRE(opposite.size() == 1);
  CHECK(opposite[0].holes.size() == 1);
  CHECK(opposite[0].area() == doctest::Approx(5 * kPi));
  // A clockwise outer loop alone still bounds material (winding -1 inside).
  const auto cw = assembleRegions({circle({0, 0}, 1, false)}, FillRule::NonZero);
  REQUIRE(cw.size() == 1);
  CHECK(cw[0].outer.signedArea() > 0);
}

TEST_CASE("shape: a point on an arc's chord (a half circle's diameter) has the right winding number") {
  // Two clockwise half circles about (30, -30): the diameter through (40, -30) is both arcs' chord.
  const Arc upper = Arc::fromAngles({30, -30}, 25, 0, -kPi);
  Arc lower = Arc::fromAngles({30, -30}, 25, kPi, -kPi);
  lower.start = upper.end;
  lower.end = upper.start;
  const Loop circle_cw{{upper, lower}};
  for (Vec2 p : {Vec2{40, -30}, Vec2{30, -30}, Vec2{6, -30}, Vec2{54, -30}}) {
    CAPTURE(p.x);
    CHECK(windingNumber(circle_cw, p) == -1);
  }
  CHECK(windingNumber(circle_cw, {56, -30}) == 0);
  CHECK(windingNumber(Loop{{Arc::circle({0, 0}, 1)}}, {0, 0}) == 1);
  CHECK(windingNumber(Loop{{Arc::circle({0, 0}, 1)}}, {0.5, 0}) == 1);  // on the full circle's "chords"
  CHECK(windingNumber(Loop{{Arc::circle({0, 0}, 1)}}, {-0.5, 0}) == 1);
}
