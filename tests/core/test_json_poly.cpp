// The project's JSON shape format and Triangle's .poly format: good files, round trips, bad files.
#include "test_util.hpp"

#include <doctest/doctest.h>
#include <matmesh/io.hpp>

#include <array>
#include <sstream>

using namespace matmesh;
using namespace matmesh::test;

namespace {

std::string errorOf(auto&& f) {
  try {
    f();
  } catch (const io::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("json: every element kind reads and round-trips exactly") {
  const std::string text = R"({"regions": [{
    "outer": [
      {"line": [[0, 0], [10, 0]]},
      {"arc": {"center": [10, 2], "start": [10, 0], "end": [10, 4], "ccw": true}},
      {"bezier": [[10, 4], [8, 6], [2, 6], [0, 4]]},
      {"nurbs": {"degree": 2, "points": [[0, 4], [-1, 2], [0, 0]], "knots": [0, 0, 0, 1, 1, 1], "weights": [1, 0.5, 1]}}
    ],
    "holes": [[{"circle": {"center": [5, 2], "radius": 1}}], {"polygon": [[2, 1], [3, 1], [3, 2]]}]
  }]})";
  const io::Drawing d = io::readJson(text, "shape.json");
  REQUIRE(d.regions.size() == 1);
  const Shape& s = d.regions[0];
  CHECK(s.outer.elements.size() == 4);
  CHECK(kindOf(s.outer.elements[1]) == ElementKind::Arc);
  CHECK(kindOf(s.outer.elements[2]) == ElementKind::Curve);
  CHECK(s.holes.size() == 2);
  CHECK(s.holes[1].elements.size() == 3);
  std::ostringstream out;
  io::writeJson(out, d.regions);
  const io::Drawing again = io::readJson(out.str(), "again.json");
  CHECK(again.regions == d.regions);
}

TEST_CASE("json: bad files name the place") {
  CHECK(errorOf([] { io::readJson("{\"regions\": [", "a.json"); }).find("a.json: invalid JSON at byte") == 0);
  CHECK(errorOf([] { io::readJson("", "a.json"); }).find("invalid JSON") != std::string::npos);
  CHECK(errorOf([] { io::readJson("{}", "a.json"); }) == "a.json: missing \"regions\" at /");
  CHECK(errorOf([] { io::readJson(R"({"regions": [{"outer": [{"line": [[0, 0], [1]]}]}]})", "a.json"); }) ==
        "a.json: expected a point [x, y] at /regions/0/outer/0/line/1");
  CHECK(errorOf([] { io::readJson(R"({"regions": [{"outer": [{"spline": []}]}]})", "a.json"); })
            .find("unknown element kind \"spline\" at /regions/0/outer/0") != std::string::npos);
  CHECK(errorOf([] {
          io::readJson(R"({"regions": [{"outer": [{"nurbs": {"degree": 3, "points": [[0,0],[1,1]], "knots": [0,1]}}]}]})", "a.json");
        }).find("needs at least 4 control points") != std::string::npos);
  CHECK(errorOf([] { io::readJson(R"({"regions": [{"outer": {"polygon": [[0,0],[1,0],[1,1e999]]}}]})", "a.json"); }) != "");
}

TEST_CASE("poly: loops from segments, holes from hole points, comments and any order") {
  // A square with a square hole, segments listed out of order and against the loop direction.
  const std::string text = R"(# a square with a hole
8 2 0 1
1 0 0 1
2 10 0 1
3 10 10 1
4 0 10 1
5 4 4 0
6 6 4 0
7 6 6 0
8 4 6 0
8 1
1 1 2 1
2 3 2 1
3 3 4 1
4 1 4 1
5 5 6 0
6 7 6 0
7 8 7 0
8 5 8 0
1
1 5 5
)";
  const io::Drawing d = io::readPoly(text, "sq.poly");
  REQUIRE(d.loops.size() == 2);
  const auto regions = assembleRegions(d.loops, d.fill_rule);
  REQUIRE(regions.size() == 1);
  CHECK(regions[0].area() == doctest::Approx(96));
  // Without the hole point the inner square is an interior constraint: material on both sides.
  std::string no_hole = text.substr(0, text.rfind("1\n1 5 5")) + "0\n";
  const io::Drawing d2 = io::readPoly(no_hole, "sq.poly");
  CHECK(d2.loops.size() == 1);
  CHECK(d2.warnings.size() == 1);
}

namespace {

// Squares (x0, y0, x1, y1) and hole points as the text of a .poly file.
std::string polySquares(const std::vector<std::array<double, 4>>& squares,
                        const std::vector<Vec2>& hole_points) {
  std::ostringstream v, s;
  int k = 0;
  for (const auto& [x0, y0, x1, y1] : squares) {
    const Vec2 p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (int i = 0; i < 4; ++i) v << 4 * k + i + 1 << " " << p[i].x << " " << p[i].y << "\n";
    for (int i = 0; i < 4; ++i)
      s << 4 * k + i + 1 << " " << 4 * k + i + 1 << " " << 4 * k + (i + 1) % 4 + 1 << "\n";
    ++k;
  }
  std::ostringstream out;
  out << 4 * k << " 2 0 0\n" << v.str() << 4 * k << " 0\n" << s.str() << hole_points.size() << "\n";
  for (size_t i = 0; i < hole_points.size(); ++i)
    out << i + 1 << " " << hole_points[i].x << " " << hole_points[i].y << "\n";
  return out.str();
}

}  // namespace

TEST_CASE("poly: nested loops and hole points, found by one sweep") {
  // A plate with a square hole (its hole point beside an island), the island with a hole of its own
  // (its hole point in the middle), and a square in the plate's material with no hole point: an
  // interior constraint, dropped.
  const std::string text = polySquares(
      {{0, 0, 10, 10}, {2, 2, 8, 8}, {3, 3, 7, 7}, {4, 4, 6, 6}, {8.5, 8.5, 9.5, 9.5}}, {{2.5, 2.5}, {5, 5}});
  const io::Drawing d = io::readPoly(text, "nest.poly");
  CHECK(d.loops.size() == 4);
  REQUIRE(d.warnings.size() == 1);
  const auto regions = assembleRegions(d.loops, d.fill_rule);
  REQUIRE(regions.size() == 2);
  CHECK(regions[0].area() == doctest::Approx(100 - 36));
  CHECK(regions[1].area() == doctest::Approx(16 - 4));
  // The same with the outer hole point outside everything: the plate's hole is material too, its
  // boundary and the island's an interior constraint each.
  const io::Drawing d2 = io::readPoly(
      polySquares({{0, 0, 10, 10}, {2, 2, 8, 8}, {3, 3, 7, 7}, {4, 4, 6, 6}}, {{20, 20}, {5, 5}}),
      "nest.poly");
  REQUIRE(d2.loops.size() == 2);
  const auto regions2 = assembleRegions(d2.loops, d2.fill_rule);
  REQUIRE(regions2.size() == 1);
  CHECK(regions2[0].area() == doctest::Approx(100 - 4));
}

TEST_CASE("poly: crossing loops are all kept, and validating them says where they cross") {
  const io::Drawing d = io::readPoly(polySquares({{0, 0, 10, 10}, {5, 5, 15, 15}}, {{7, 7}}), "cross.poly");
  REQUIRE(d.loops.size() == 2);
  CHECK(firstError(validateLoops(d.loops, 20)).find("cross") != std::string::npos);
}

TEST_CASE("poly: bad files name the line") {
  CHECK(errorOf([] { io::readPoly("3 2 0 0\n1 0 0\n2 1 0\n", "t.poly"); }).find("t.poly: ") == 0);
  CHECK(errorOf([] { io::readPoly("3 2 0 0\n1 0 0\n2 1 x\n3 0 1\n", "t.poly"); }) == "t.poly: 'x' is not a number at line 3");
  CHECK(errorOf([] { io::readPoly("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 9\n", "t.poly"); })
            .find("vertex 9, which does not exist at line 8") != std::string::npos);
  CHECK(errorOf([] { io::readPoly("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n2 2 3\n", "t.poly"); })
            .find("open loop") != std::string::npos);
  CHECK(errorOf([] { io::readPoly("0 2 0 0\n", "t.poly"); }).find(".node") != std::string::npos);
  CHECK(errorOf([] { io::readPoly("", "t.poly"); }).find("missing the vertex header") != std::string::npos);
  CHECK(errorOf([] { io::readPoly("3 3 0 0\n", "t.poly"); }).find("two-dimensional") != std::string::npos);
}

TEST_CASE("chainLoops: joins loose elements in any order and direction, snapping small gaps") {
  std::vector<Element> e{Line{{1, 0}, {1, 1}}, Line{{0, 1}, {0, 0}}, Line{{1, 1 + 1e-9}, {0, 1}}, Line{{1, 0}, {0, 0}}};
  const auto loops = io::chainLoops(e, 1e-6, "x");
  REQUIRE(loops.size() == 1);
  CHECK(loops[0].maxGap() == 0.0);
  CHECK(std::abs(loops[0].signedArea()) == doctest::Approx(1));
  CHECK(errorOf([] { io::chainLoops({Line{{0, 0}, {1, 0}}, Line{{1, 0}, {1, 1}}}, 1e-6, "x"); }).find("open loop") !=
        std::string::npos);
  CHECK(errorOf([] {
          io::chainLoops({Line{{0, 0}, {1, 0}}, Line{{1, 0}, {0, 0}}, Line{{1, 0}, {2, 0}}, Line{{2, 0}, {1, 0}}}, 1e-6, "x");
        }).find("may not branch") != std::string::npos);
}
