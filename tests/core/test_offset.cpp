// Offset (grass-fire) contours cut from the Voronoi regions (offsetContours, mat.hpp) against brute
// force: every sampled contour point at distance h from the shape's elements, loops closed, the area
// they enclose equal to the area of the points farther than h from the boundary (in closed form where
// it is known, by a grid count otherwise), and the number of contours changing at the right stages;
// on polygons, arcs, the shipped samples, the reader tests' glyphs and splines, and random stars, at,
// just below and between the stages.
#include <matmesh/approximate.hpp>
#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>
#include <matmesh/validate.hpp>

#include "test_util.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

using namespace matmesh;

namespace {

MedialAxis axisOf(const Shape& s) {
  MedialAxis m = computeMedialAxis(s, {.threshold_angle_deg = 180});
  std::ostringstream os;
  for (const auto& p : checkMedialAxis(m)) os << "\n" << p;
  INFO(m);
  REQUIRE(m.error == "");
  REQUIRE(os.str() == "");
  return m;
}

double enclosedArea(const std::vector<OffsetContour>& cs) {
  double a = 0;
  for (const auto& c : cs) a += c.loop.signedArea();
  return a;
}

double contourLength(const std::vector<OffsetContour>& cs) {
  double l = 0;
  for (const auto& c : cs) l += c.loop.perimeter();
  return l;
}

// The invariants every contour set must satisfy; returns "" or the first problem.
std::string checkContours(const Shape& s, const MedialAxis& m, const std::vector<OffsetContour>& cs,
                          double h) {
  const double diag = s.boundingBox().diagonal();
  std::ostringstream os;
  for (size_t c = 0; c < cs.size(); ++c) {
    const Loop& loop = cs[c].loop;
    if (loop.elements.size() != cs[c].elements.size())
      os << "contour " << c << ": element ids do not match\n";
    if (loop.maxGap() > 1e-12 * diag) os << "contour " << c << ": gap " << loop.maxGap() << "\n";
    for (size_t i = 0; i < loop.elements.size(); ++i) {
      const Element& e = loop.elements[i];
      const int id = cs[c].elements[i];
      if (id < 0 || id >= static_cast<int>(m.elements.size())) {
        os << "contour " << c << ": element id " << id << "\n";
        continue;
      }
      // A piece is the offset of its element: a line for a line, an arc otherwise.
      if ((m.elements[id].kind == MatElement::Kind::Line) != (kindOf(e) == ElementKind::Line))
        os << "contour " << c << ", piece " << i << ": not the kind of its element's offset\n";
      for (int k = 0; k <= 8; ++k) {
        const Vec2 p = pointAt(e, k / 8.0);
        const double d = test::boundaryDistance(s, p), de = distanceTo(m.elements[id], p);
        if (std::abs(d - h) > 1e-9 * diag || std::abs(de - h) > 1e-9 * diag || !s.contains(p)) {
          os << "contour " << c << ", piece " << i << " at " << k << "/8: (" << p.x << ", " << p.y
             << ") at distance " << d << " (its element " << de << "), h " << h << "\n";
          break;
        }
      }
    }
  }
  return os.str();
}

// Area of the points of the shape farther than h from its boundary, by counting an n × n grid of cell
// centres; with its uncertainty (the cells the contours pass through).
struct GridArea {
  double area, error;
};
GridArea gridArea(const Shape& s, double h, double perimeter, int n = 400) {
  const Box b = s.boundingBox();
  const Vec2 cell = b.size() / double(n);
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Vec2 p = b.min + Vec2{(i + 0.5) * cell.x, (j + 0.5) * cell.y};
      inside += s.contains(p) && test::boundaryDistance(s, p) > h;
    }
  }
  return {inside * cell.x * cell.y, 0.5 * perimeter * std::max(cell.x, cell.y)};
}

// Offsets h strictly between consecutive stages (and before the first), where the contour topology
// is constant.
std::vector<double> betweenStages(const MedialAxis& m) {
  std::vector<double> hs;
  double prev = 0;
  for (const auto& st : m.stages) {
    hs.push_back(prev + 0.5 * (st.h - prev));
    prev = st.h;
  }
  return hs;
}

// Between every two stages: the contours are at distance h and enclose the grid-counted area.
void checkBetweenStages(const Shape& s, const MedialAxis& m) {
  for (double h : betweenStages(m)) {
    const auto cs = offsetContours(m, h);
    INFO("h " << h);
    CHECK(checkContours(s, m, cs, h) == "");
    const GridArea g = gridArea(s, h, contourLength(cs));
    CHECK(std::abs(enclosedArea(cs) - g.area) <= g.error);
  }
}

Shape dumbbell(double neck) {
  const double lo = 5 - neck / 2, hi = 5 + neck / 2;
  const std::vector<Vec2> p{{0, 0},   {10, 0},  {10, lo}, {20, lo}, {20, 0},  {30, 0},
                            {30, 10}, {20, 10}, {20, hi}, {10, hi}, {10, 10}, {0, 10}};
  return {test::polygon(p), {}};
}

// Teeth of width 10 and height 16 standing on a base 4 high, 4 apart.
Shape comb(int teeth) {
  std::vector<Vec2> p{{0, 0}, {14.0 * teeth - 4, 0}};
  for (int i = teeth - 1; i >= 0; --i) {
    const double x0 = 14.0 * i, x1 = x0 + 10;
    p.push_back({x1, 20});
    p.push_back({x0, 20});
    if (i > 0) {
      p.push_back({x0, 4});
      p.push_back({x0 - 4, 4});
    }
  }
  return {test::polygon(p), {}};
}

}  // namespace

TEST_CASE("offset: rectangles shrink to (w - 2h)(l - 2h)") {
  for (Vec2 size : {Vec2{2, 2}, Vec2{4, 2}, Vec2{10, 1}, Vec2{3, 7}}) {
    const Shape s{test::rectangle({-1, 0.5}, Vec2{-1, 0.5} + size), {}};
    const MedialAxis m = axisOf(s);
    const double half = std::min(size.x, size.y) / 2;
    for (double f : {0.01, 0.25, 0.5, 0.9, 0.999}) {
      const double h = f * half;
      const auto cs = offsetContours(m, h);
      INFO("rectangle " << size.x << " x " << size.y << ", h " << h);
      REQUIRE(cs.size() == 1);
      CHECK(checkContours(s, m, cs, h) == "");
      CHECK(cs[0].loop.elements.size() == 4);
      CHECK(enclosedArea(cs) == doctest::Approx((size.x - 2 * h) * (size.y - 2 * h)).epsilon(1e-12));
    }
  }
}

TEST_CASE("offset: regular polygons shrink to similar polygons about their centre") {
  for (int n : {3, 5, 6, 8, 12}) {
    const Shape s{test::regularPolygon({1, 2}, 3, n, 0.3), {}};
    const MedialAxis m = axisOf(s);
    const double inradius = 3 * std::cos(kPi / n);
    for (double f : {0.1, 0.5, 0.95}) {
      const double h = f * inradius;
      const auto cs = offsetContours(m, h);
      INFO(n << "-gon, h " << h);
      REQUIRE(cs.size() == 1);
      CHECK(checkContours(s, m, cs, h) == "");
      CHECK(cs[0].loop.elements.size() == static_cast<size_t>(n));
      CHECK(enclosedArea(cs) == doctest::Approx(s.area() * (1 - f) * (1 - f)).epsilon(1e-11));
    }
  }
}

TEST_CASE("offset: an L shape rounds its reflex corner with an arc of radius h") {
  const Shape s{test::polygon({{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}), {}};
  const MedialAxis m = axisOf(s);
  // Before the first stage: A - P h + h² (Σ convex cot(θ/2) - Σ reflex (β - π) / 2), five right-angled
  // convex corners and one reflex corner of 3π/2.
  for (double h : {0.5, 1.0, 2.0, 3.0}) {
    REQUIRE(h < m.stages.front().h);
    const auto cs = offsetContours(m, h);
    INFO("h " << h);
    REQUIRE(cs.size() == 1);
    CHECK(checkContours(s, m, cs, h) == "");
    int arcs = 0;
    for (const Element& e : cs[0].loop.elements) arcs += kindOf(e) == ElementKind::Arc;
    CHECK(arcs == 1);
    CHECK(enclosedArea(cs) == doctest::Approx(300 - 80 * h + h * h * (5 - kPi / 4)).epsilon(1e-12));
  }
  checkBetweenStages(s, m);
}

TEST_CASE("offset: a square with a square hole: the hole grows rounded corners, then both fronts meet") {
  const Shape s = normalize({test::rectangle({0, 0}, {10, 10}), {test::rectangle({4, 4}, {6, 6})}});
  const MedialAxis m = axisOf(s);
  for (double h : {0.3, 1.0, 1.9}) {
    const auto cs = offsetContours(m, h);
    INFO("h " << h);
    REQUIRE(cs.size() == 2);
    CHECK(checkContours(s, m, cs, h) == "");
    // One contour goes round the outside counter-clockwise, the other round the hole clockwise.
    CHECK(cs[0].loop.signedArea() * cs[1].loop.signedArea() < 0);
    const double hole = (2 + 2 * h) * (2 + 2 * h) - (4 - kPi) * h * h;
    CHECK(enclosedArea(cs) == doctest::Approx((10 - 2 * h) * (10 - 2 * h) - hole).epsilon(1e-12));
  }
  // The gap between hole and outside is 4 wide: beyond h = 2 only the corners remain, four contours.
  const auto corners = offsetContours(m, 2.2);
  CHECK(corners.size() == 4);
  CHECK(checkContours(s, m, corners, 2.2) == "");
  checkBetweenStages(s, m);
}

TEST_CASE("offset: a dumbbell splits in two where its neck burns through") {
  for (double neck : {2.0, 4.0}) {
    const Shape s = dumbbell(neck);
    const MedialAxis m = axisOf(s);
    INFO("neck " << neck);
    CHECK(offsetContours(m, 0.5 * neck / 2).size() == 1);
    CHECK(offsetContours(m, 0.99 * neck / 2).size() == 1);
    CHECK(offsetContours(m, 1.01 * neck / 2).size() == 2);
    CHECK(offsetContours(m, 4.9).size() == 2);
    // At the neck's half-width itself the neck, at constant radius, counts as burnt.
    const auto at = offsetContours(m, neck / 2);
    CHECK(at.size() == 2);
    CHECK(checkContours(s, m, at, neck / 2) == "");
    checkBetweenStages(s, m);
  }
}

// A neck pinched by two reflex vertices 2 apart: the initial branch point is an interior minimum of
// the radius function of the two points' bisector.
TEST_CASE("offset: a dumbbell with a pinched neck splits at the pinch") {
  const std::vector<Vec2> p{{0, 0},   {10, 0},  {10, 3}, {15, 4}, {20, 3}, {20, 0},  {30, 0},
                            {30, 10}, {20, 10}, {20, 7}, {15, 6}, {10, 7}, {10, 10}, {0, 10}};
  const Shape s{test::polygon(p), {}};
  const MedialAxis m = axisOf(s);
  bool pinch = false;
  for (const auto& p : m.branch_points)
    pinch |= p.kind == BranchPoint::Kind::Initial && distance(p.position, {15, 5}) < 1e-9 &&
             std::abs(p.h - 1) < 1e-9;
  CHECK(pinch);
  CHECK(offsetContours(m, 0.99).size() == 1);
  CHECK(offsetContours(m, 1.01).size() == 2);
  const auto at = offsetContours(m, 1.0);
  CHECK(at.size() == 2);
  CHECK(checkContours(s, m, at, 1.0) == "");
  checkBetweenStages(s, m);
}

TEST_CASE("offset: a comb's base burns through between its teeth, one contour per tooth") {
  const Shape s = comb(4);
  const MedialAxis m = axisOf(s);
  CHECK(offsetContours(m, 1.0).size() == 1);
  CHECK(offsetContours(m, 1.99).size() == 1);
  CHECK(offsetContours(m, 2.01).size() == 4);
  CHECK(offsetContours(m, 4.9).size() == 4);
  CHECK(offsetContours(m, 5.01).empty());
  checkBetweenStages(s, m);
}

TEST_CASE("offset: the number of contours changes only at stages") {
  for (const Shape& s : {comb(3), dumbbell(3),
                         normalize({test::rectangle({0, 0}, {10, 10}), {test::rectangle({4, 4}, {6, 6})}})}) {
    const MedialAxis m = axisOf(s);
    double prev = 0;
    for (const auto& st : m.stages) {
      const double eps = 1e-6 * (st.h - prev);
      const size_t n0 = offsetContours(m, prev + eps).size(), n1 = offsetContours(m, st.h - eps).size();
      INFO("between stages at " << prev << " and " << st.h);
      CHECK(n0 == n1);
      prev = st.h;
    }
  }
}

TEST_CASE("offset: h at every stage closes its loops - h <= 0 and h >= the largest radius give none") {
  for (const Shape& s :
       {comb(3), dumbbell(3),
        Shape{test::polygon({{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}), {}}}) {
    const MedialAxis m = axisOf(s);
    for (const auto& st : m.stages) {
      const auto cs = offsetContours(m, st.h);
      INFO("stage h " << st.h);
      CHECK(checkContours(s, m, cs, st.h) == "");
    }
    CHECK(offsetContours(m, 0).empty());
    CHECK(offsetContours(m, -1).empty());
    CHECK(offsetContours(m, m.stages.back().h).empty());
    CHECK(offsetContours(m, 2 * m.stages.back().h).empty());
  }
  MedialAxis bad;
  bad.error = "broken";
  CHECK(offsetContours(bad, 1).empty());
}

TEST_CASE("offset: curved shapes: convex arcs shrink to concentric arcs, concave ones grow") {
  SUBCASE("a stadium: 10 long, ends of radius 2") {
    Loop l;
    l.elements = {Line{{0, 0}, {10, 0}}, Arc{{10, 2}, 2, {10, 0}, {10, 4}, true}, Line{{10, 4}, {0, 4}},
                  Arc{{0, 2}, 2, {0, 4}, {0, 0}, true}};
    const Shape s{l, {}};
    const MedialAxis m = axisOf(s);
    for (double h : {0.1, 1.0, 1.9}) {
      const auto cs = offsetContours(m, h);
      INFO("h " << h);
      REQUIRE(cs.size() == 1);
      CHECK(checkContours(s, m, cs, h) == "");
      CHECK(enclosedArea(cs) == doctest::Approx(10 * (4 - 2 * h) + kPi * (2 - h) * (2 - h)).epsilon(1e-12));
    }
  }
  SUBCASE("a 10 x 6 rectangle with corners rounded to radius 1") {
    Loop l;
    l.elements = {Line{{1, 0}, {9, 0}},   Arc{{9, 1}, 1, {9, 0}, {10, 1}, true},
                  Line{{10, 1}, {10, 5}}, Arc{{9, 5}, 1, {10, 5}, {9, 6}, true},
                  Line{{9, 6}, {1, 6}},   Arc{{1, 5}, 1, {1, 6}, {0, 5}, true},
                  Line{{0, 5}, {0, 1}},   Arc{{1, 1}, 1, {0, 1}, {1, 0}, true}};
    const Shape s{l, {}};
    const MedialAxis m = axisOf(s);
    for (double h : {0.2, 0.7, 1.5, 2.9}) {
      const auto cs = offsetContours(m, h);
      INFO("h " << h);
      REQUIRE(cs.size() == 1);
      CHECK(checkContours(s, m, cs, h) == "");
      const double corner = h < 1 ? (4 - kPi) * (1 - h) * (1 - h) : 0.0;  // the corners sharpen at h = 1
      CHECK(enclosedArea(cs) == doctest::Approx((10 - 2 * h) * (6 - 2 * h) - corner).epsilon(1e-12));
    }
  }
  SUBCASE("a square with a round hole made of two half circles") {
    Loop hole;
    hole.elements = {Arc{{5, 5}, 1, {6, 5}, {4, 5}, true}, Arc{{5, 5}, 1, {4, 5}, {6, 5}, true}};
    const Shape s = normalize({test::rectangle({0, 0}, {10, 10}), {hole}});
    const MedialAxis m = axisOf(s);
    for (double h : {0.5, 1.5, 1.99}) {
      const auto cs = offsetContours(m, h);
      INFO("h " << h);
      REQUIRE(cs.size() == 2);
      CHECK(checkContours(s, m, cs, h) == "");
      CHECK(enclosedArea(cs) ==
            doctest::Approx((10 - 2 * h) * (10 - 2 * h) - kPi * (1 + h) * (1 + h)).epsilon(1e-12));
    }
    CHECK(offsetContours(m, 2.1).size() == 4);
  }
  SUBCASE("a rectangle with a concave half-circle notch") {
    Loop l;
    l.elements = {Line{{0, 0}, {10, 0}}, Line{{10, 0}, {10, 6}},
                  Line{{10, 6}, {7, 6}}, Arc{{5, 6}, 2, {7, 6}, {3, 6}, false},
                  Line{{3, 6}, {0, 6}},  Line{{0, 6}, {0, 0}}};
    const Shape s{l, {}};
    const MedialAxis m = axisOf(s);
    checkBetweenStages(s, m);
    // The notch leaves 4 of material under it: the two sides part at h = 2.
    CHECK(offsetContours(m, 1.9).size() == 1);
    CHECK(offsetContours(m, 2.1).size() == 2);
  }
}

TEST_CASE("offset: the shipped samples, curves approximated, at every stage and between stages") {
  for (const char* name :
       {"rectangle.json", "plate.json", "bracket.json", "cam.json", "washer-and-tab.svg"}) {
    for (const pipeline::Region& region :
         test::prepareFile(std::string(MATMESH_ASSETS) + "/" + name).regions) {
      const Shape& s = region.shape;
      const MedialAxis m = axisOf(s);
      INFO(name);
      REQUIRE_FALSE(m.stages.empty());
      for (double h : betweenStages(m)) {
        const auto cs = offsetContours(m, h);
        INFO("h " << h);
        REQUIRE_FALSE(cs.empty());
        CHECK(checkContours(s, m, cs, h) == "");
      }
      for (const auto& st : m.stages) CHECK(checkContours(s, m, offsetContours(m, st.h), st.h) == "");
      const double h = 0.5 * m.stages.front().h;
      const auto cs = offsetContours(m, h);
      const GridArea g = gridArea(s, h, contourLength(cs), 200);
      CHECK(std::abs(enclosedArea(cs) - g.area) <= g.error);
    }
  }
}

// Just below a stage a vanishing piece is as short as the axis is exact: its two ends may come out in
// either order (an arc taken the long way would be a whole circle), and where two offsets are nearly
// tangent (the normals of a biarc's G1 joints) their intersection drifts along the tangent. The glyphs,
// words and splines of the reader tests have both, with curve radii far beyond their size.
TEST_CASE("offset: the reader tests' glyphs and splines at, just below and just above every stage") {
  int shapes = 0;
  for (const char* dir : {"/svg", "/dxf"}) {
    for (const auto& f : std::filesystem::directory_iterator(std::string(MATMESH_TEST_DATA) + dir)) {
      const std::string name = f.path().filename().string();
      // The DXF versions of one drawing are the same shapes: one version is enough.
      if (!name.ends_with(".svg") && !name.ends_with("_R2018.dxf")) continue;
      for (const pipeline::Region& region : test::prepareFile(f.path().string()).regions) {
        const Shape& s = region.shape;
        const MedialAxis m = axisOf(s);
        INFO(name);
        // A dozen stages of each, spread over all of them (glyphs have hundreds).
        const size_t step = std::max<size_t>(1, m.stages.size() / 12);
        for (size_t k = 0; k < m.stages.size(); k += step) {
          const OffsetStage& st = m.stages[k];
          for (double h : {st.h * (1 - 1e-9), st.h, st.h * (1 + 1e-9)}) {
            INFO("h " << h << " (stage " << st.h << ")");
            CHECK(checkContours(s, m, offsetContours(m, h), h) == "");
          }
        }
        ++shapes;
      }
    }
  }
  CHECK(shapes > 10);
}

TEST_CASE("offset: random star polygons (reflex vertices) at, just below and between their stages") {
  const unsigned seed = 7;
  std::mt19937 rng(seed);
  int valid = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::uniform_int_distribution<int> un(4, 40);
    std::vector<Vec2> p;
    for (Vec2 v : test::randomStar(rng, un(rng), {0, 0}, 0.3, 1.0))
      p.push_back({std::round(v.x * 1e6), std::round(v.y * 1e6)});
    const Shape s = normalize({test::polygon(p), {}});
    if (hasErrors(validate(s))) continue;  // an angular gap above π crosses itself
    ++valid;
    const MedialAxis m = axisOf(s);
    INFO("seed " << seed << " trial " << trial);
    double prev = 0;
    for (const auto& st : m.stages) {
      for (double h : {0.5 * (prev + st.h), st.h * (1 - 1e-9), st.h}) {
        INFO("h " << h << " (stage " << st.h << ")");
        CHECK(checkContours(s, m, offsetContours(m, h), h) == "");
      }
      prev = st.h;
    }
  }
  CHECK(valid > 30);
}
