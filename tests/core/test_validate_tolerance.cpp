// The tolerance zone of the readers and the validator (README, "Validation"): elements shorter than the
// join tolerance are dropped and their neighbours joined with arc ends kept on their circles; elements
// separated only by such short elements, and the two sides of a sharp corner or cusp, are not touching;
// real crossings and touches still are. The shapes are those a survey of CAD plates and font glyphs
// found rejected: fillets of radius w/2 - L/2 with a line L between, a stadium of four bulges with one
// vertex 1 ulp off, a glyph-like 0.5° cusp between two quadratics (and the glyph that prompted it,
// whose curves turn out to cross just past the tip).
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <matmesh/io.hpp>
#include <matmesh/validate.hpp>
#include <sstream>

#include "test_util.hpp"

using namespace matmesh;
using namespace matmesh::test;

namespace {

// The preparation stage on a file holding `text` (it reads by extension): the regions as read, the
// warnings, or the error.
struct Load {
  struct {
    std::vector<Shape> regions;
    std::vector<std::string> warnings;
  } loaded;
  std::string error;
};
Load loadText(const std::string& text, const std::string& ext) {
  const auto path =
      std::filesystem::temp_directory_path() / ("matmesh-tolerance-" + std::to_string(::getpid()) + ext);
  std::ofstream(path) << text;
  const pipeline::Result r = prepareFile(path.string());
  Load l;
  for (const pipeline::Region& region : r.regions) l.loaded.regions.push_back(region.input);
  l.loaded.warnings = r.warnings;
  if (r.error) l.error = r.error->message;
  std::filesystem::remove(path);
  return l;
}

std::string jsonOf(const Shape& s) {
  std::ostringstream out;
  io::writeJson(out, {s});
  return out.str();
}

// Every arc's end points on its circle to rounding, every joint exact: what the medial axis needs.
void checkJoints(const Shape& s) {
  const double diag = s.boundingBox().diagonal();
  CHECK(s.outer.maxGap() == 0.0);
  for (const Element& e : s.outer.elements)
    if (const auto* a = std::get_if<Arc>(&e)) {
      CHECK(std::abs(distance(a->start, a->center) - a->radius) <= 1e-14 * diag);
      CHECK(std::abs(distance(a->end, a->center) - a->radius) <= 1e-14 * diag);
    }
}

// A 20 x 10 plate with a 4-wide notch from the top down to y = 4, its bottom two concave fillets of
// radius 2 - L/2 joined by a line of length L (none when L = 0).
Shape notch(double L) {
  const double r = 2 - L / 2;
  Loop l;
  l.elements = {Line{{0, 0}, {20, 0}}, Line{{20, 0}, {20, 10}}, Line{{20, 10}, {12, 10}},
                Line{{12, 10}, {12, 4 + r}}};
  const Vec2 cr{10 + L / 2, 4 + r}, cl{10 - L / 2, 4 + r};
  l.elements.push_back(Arc{cr, r, {12, 4 + r}, {cr.x, 4}, false});
  if (L > 0) l.elements.push_back(Line{{cr.x, 4}, {cl.x, 4}});
  l.elements.push_back(Arc{cl, distance(cl, {cl.x, 4}), {cl.x, 4}, {8, 4 + r}, false});
  for (const Element& e :
       std::vector<Element>{Line{{8, 4 + r}, {8, 10}}, Line{{8, 10}, {0, 10}}, Line{{0, 10}, {0, 0}}})
    l.elements.push_back(e);
  return {l, {}};
}

// A 20 x 4 bar whose right end is two convex fillets of radius 2 - L/2 with a line of length L between.
Shape tab(double L) {
  const double r = 2 - L / 2;
  const Vec2 lo{18 + L / 2, r}, hi{18 + L / 2, 4 - r};
  Loop l;
  l.elements = {Line{{0, 0}, {lo.x, 0}}, Arc{lo, r, {lo.x, 0}, {20, r}, true}};
  if (L > 0) l.elements.push_back(Line{{20, r}, {20, 4 - r}});
  l.elements.push_back(Arc{hi, distance(hi, {20, 4 - r}), {20, 4 - r}, {hi.x, 4}, true});
  l.elements.push_back(Line{{hi.x, 4}, {0, 4}});
  l.elements.push_back(Line{{0, 4}, {0, 0}});
  return {l, {}};
}

// L / diagonal from 1e-12 to 1e-5, four steps a decade, and both sides of the join tolerance 1e-6.
std::vector<double> sweep() {
  std::vector<double> f{0.0, 0.99e-6, 1.01e-6};
  for (int k = 0; k <= 28; ++k) f.push_back(std::pow(10.0, -12 + k / 4.0));
  return f;
}

void checkSweep(Shape (*make)(double), double diag) {
  for (double f : sweep()) {
    CAPTURE(f);
    const Shape s = make(f * diag);
    const Load l = loadText(jsonOf(s), ".json");
    REQUIRE(l.error == "");
    REQUIRE(l.loaded.regions.size() == 1);
    const Shape& got = l.loaded.regions[0];
    CHECK(got.area() == doctest::Approx(s.area()).epsilon(1e-9));
    checkJoints(got);
    // Without tidy, the short line stays and the fillets either side of it are adjacent in effect.
    if (f > 1.5e-9) CHECK(firstError(s) == "");
    if (std::abs(f / 1e-6 - 1) < 1e-3) continue;  // at the tolerance itself, either way is right
    // Dropped with a warning naming the line exactly when it is shorter than the join tolerance.
    const bool dropped = f > 0 && f < 1e-6;
    CHECK(got.outer.elements.size() == s.outer.elements.size() - (dropped ? 1 : 0));
    REQUIRE(l.loaded.warnings.size() == (dropped ? 1u : 0u));
    if (dropped)
      CHECK(l.loaded.warnings[0].find("dropped a line shorter than the join tolerance") != std::string::npos);
  }
}

}  // namespace

TEST_CASE("tolerance: a notch whose fillets meet across a line of any length from 0 to 1e-5 x diagonal") {
  checkSweep(notch, std::hypot(20.0, 10.0));
  const Load l = loadText(jsonOf(notch(1e-8 * std::hypot(20.0, 10.0))), ".json");
  REQUIRE(l.loaded.warnings.size() == 1);
  CHECK(l.loaded.warnings[0].find("outer loop, element 6") != std::string::npos);
}

TEST_CASE(
    "tolerance: a tab whose convex fillets meet across a line of any length from 0 to 1e-5 x diagonal") {
  checkSweep(tab, std::hypot(20.0, 4.0));
  // The fillets are joined where their circles meet, each extended by half the line: on both circles.
  Shape s = tab(1e-7 * std::hypot(20.0, 4.0));
  tidy(s);
  REQUIRE(s.outer.elements.size() == 5);
  const Vec2 joint = std::get<Arc>(s.outer.elements[1]).end;
  CHECK(joint.x == doctest::Approx(20));
  CHECK(std::abs(joint.y - 2) <= 1e-9);
  checkJoints(s);
}

TEST_CASE("tolerance: joinEnds meets arcs on their circles, and refits them when the circles do not meet") {
  // Line then arc: the line moves to the arc's end.
  const Arc quarter = Arc::fromAngles({1, 1}, 1, -kPi / 2, kPi / 2);
  Element line = Line{{0, 0}, {1, 1e-7}}, arc = quarter;
  joinEnds(line, arc, 1e-6);
  CHECK(std::get<Arc>(arc) == quarter);
  CHECK(std::get<Line>(line).b == quarter.start);
  // An S-curve across a dropped line: two tangent arcs on opposite sides, whose circles do not meet
  // near the ends: both refitted through the middle point.
  Element a = Arc{{0, 1}, 1, {-1, 1}, {0, 0}, true}, b = Arc{{1e-7, -1}, 1, {1e-7, 0}, {1 + 1e-7, -1}, false};
  joinEnds(a, b, 1e-6);
  const Arc& aa = std::get<Arc>(a);
  const Arc& ab = std::get<Arc>(b);
  CHECK(aa.end == ab.start);
  CHECK(distance(aa.end, {0.5e-7, 0}) <= 1e-15);
  for (const Arc* x : {&aa, &ab}) {
    CHECK(std::abs(distance(x->start, x->center) - x->radius) <= 4e-15);
    CHECK(std::abs(distance(x->end, x->center) - x->radius) <= 4e-15);
    CHECK(x->radius == doctest::Approx(1).epsilon(1e-6));
  }
  CHECK(aa.sweep() == doctest::Approx(kPi / 2).epsilon(1e-6));
  // A near-full arc alone closes into the full circle.
  Element c = Arc::fromAngles({0, 0}, 1, 0, 2 * kPi - 1e-9);
  joinEnds(c, c, 1e-6);
  CHECK(std::get<Arc>(c).isFullCircle());
}

TEST_CASE("tolerance: drops never empty a loop, and what is left still has to bound something") {
  // A run of short segments along one side (each half the tolerance, 25 in all) is thinned, not
  // collapsed: the side keeps its shape within the tolerance.
  std::vector<Vec2> p{{0, 0}, {10, 0}, {10, 10}};
  const double eps = 1e-6 * std::hypot(10.0, 10.0);
  for (int k = 0; k <= 25; ++k) p.push_back({0, 10 - k * eps / 2});
  Shape s{polygon(p), {}};
  const auto w = tidy(s);
  CHECK(w.size() > 10);
  CHECK(s.outer.elements.size() > 8);
  CHECK(firstError(s) == "");
  CHECK(s.area() == doctest::Approx(100).epsilon(1e-6));  // corners cut by at most the tolerance
  // A hole smaller than the tolerance is not dropped silently: it is a degenerate loop.
  Shape speck{rectangle({0, 0}, {10, 10}), {polygon({{5, 5}, {5, 5 + 1e-7}, {5 + 1e-7, 5}})}};
  CHECK(tidy(speck).empty());
  CHECK(firstError(speck).find(
            "degenerate loop: only 0 of its elements are longer than the join tolerance") == 0);
  CHECK(firstError(speck).find("hole 1") != std::string::npos);
  // A needle whose base is shorter than the tolerance: without tidy, its two long sides are adjacent
  // at both ends, and a loop of two lines bounds nothing.
  CHECK(firstError({polygon({{0, 0}, {10, 0}, {0, 1e-6}}), {}}).find("degenerate loop: only 2") == 0);
  Shape needle{polygon({{0, 0}, {10, 0}, {0, 1e-6}}), {}};
  tidy(needle);
  CHECK(firstError(needle) != "");
  // Nor a needle whose far end lies within the tolerance of the other side (a touch, not a corner).
  CHECK(firstError({polygon({{0, 0}, {10, 0}, {5, 1e-6}}), {}}).find("touches itself") != std::string::npos);
}

TEST_CASE("tolerance: a stadium of four quarter-arc bulges with one vertex 1 ulp off is valid") {
  // Two consecutive arcs lie on one circle; their centres differ by rounding, so the circles'
  // "intersection" is a point anywhere (it was reported as a touch outside the shape).
  auto stadium = [](const std::string& y) {
    return std::string(
               "0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n100\nAcDbEntity\n8\n0\n100\nAcDbPolyline\n90\n6\n70\n"
               "1\n") +
           "10\n262.4042117486055\n20\n38.43385033954518\n42\n-0.41421356237309503\n" +
           "10\n281.6211369183781\n20\n19.21692516977259\n42\n-0.41421356237309503\n" +
           "10\n262.4042117486055\n20\n0.0\n" + "10\n19.21692516977259\n20\n0.0\n42\n-0.41421356237309503\n" +
           "10\n0.0\n20\n" + y + "\n42\n-0.41421356237309503\n" +
           "10\n19.21692516977259\n20\n38.43385033954518\n" + "0\nENDSEC\n0\nEOF\n";
  };
  for (const std::string y : {"19.21692516977259", "19.216925169772598", "19.216925169772594"}) {
    CAPTURE(y);
    const Load l = loadText(stadium(y), ".dxf");
    CHECK(l.error == "");
    REQUIRE(l.loaded.regions.size() == 1);
    CHECK(l.loaded.regions[0].area() == doctest::Approx(10506.783197).epsilon(1e-9));
  }
  // The same with two arcs of one circle split anywhere, centres 1 ulp apart.
  const Vec2 c{19.21692516977259, 19.21692516977259};
  Arc a = Arc::fromAngles(c, 19.21692516977259, -kPi / 2, -kPi / 2),
      b = Arc::fromAngles(c, 19.21692516977259, kPi, -kPi / 2);
  b.center.x = std::nextafter(c.x, 100.0);
  b.start = a.end;
  CHECK(firstError({Loop{{a, b, Line{b.end, a.start}}}, {}}) == "");
}

TEST_CASE("tolerance: a 0.5 degree cusp between two quadratics is a corner, not a self-intersection") {
  // Both sides bend the same way, so they stay within the tolerance of each other for about 50 times the
  // tolerance from the tip, over several of the pieces the validator flattens them into.
  const double t = 0.5 * kPi / 180;
  const Vec2 v{0, 0}, a1{0.01, 0.01}, a2{0.0095, 0.0105};
  const Nurbs lower = Nurbs::bezier({v, {0.01, 0}, a1});
  const Nurbs upper = Nurbs::bezier({a2, 0.01 * Vec2{std::cos(t), std::sin(t)}, v});
  const Loop cusp{{lower, Line{a1, {2, 0.01}}, Line{{2, 0.01}, {2, 2}}, Line{{2, 2}, {0.0095, 2}},
                   Line{{0.0095, 2}, a2}, upper}};
  CHECK(firstError({cusp, {}}) == "");
  // The upper curve leaving the tip on the other side of the lower one crosses it further out.
  Loop crossed = cusp;
  crossed.elements.back() = Nurbs::bezier({a2, 0.01 * Vec2{std::cos(t), -std::sin(t)}, v});
  CHECK(firstError({crossed, {}}).find("self-intersecting loop") == 0);
  CHECK(firstError({crossed, {}}).find("outer loop, element 1 and outer loop, element 6") !=
        std::string::npos);
  // DejaVu Serif Bold's delta: its first and last quadratics leave the tip at 0.49 degrees and cross
  // 0.107 units out, 1.4e-7 of the diagonal apart at most before: a crossing, however small.
  const std::string delta =
      "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\""
      "M356 -1022Q193 -1116 193 -1260Q193 -1429 326 -1498Q332 -1501 338 -1504Q467 -1567 684 -1567"
      "Q784 -1567 907 -1554Q1027 -1541 1143 -1517V-1304H1031Q1026 -1340 1010 -1361Q1000 -1375 955 -1408"
      "Q889 -1454 782 -1454Q662 -1454 598 -1406L565 -1379Q526 -1344 534 -1256Q548 -1092 684 -1092"
      "Q967 -1092 1125 -944Q1284 -794 1284 -532Q1284 -270 1124.5 -120.5Q965 29 684 29"
      "Q403 29 243.5 -120.5Q84 -270 84 -532Q84 -795 244 -944Q339 -1032 356 -1022Z\"/></svg>";
  const std::string error = loadText(delta, ".svg").error;
  CHECK(error.find("self-intersecting loop: it crosses itself at (355.9") != std::string::npos);
  CHECK(error.find("loop 1, element 1 and loop 1, element 23") != std::string::npos);
}

TEST_CASE("tolerance: loose DXF LINE and ARC entities with a line shorter than the gap between two fillets") {
  // The notch as loose entities; ARC end points come from angles, a rounding away from the lines'.
  auto dxf = [](double L) {
    const double r = 2 - L / 2;
    std::ostringstream s;
    s.precision(17);
    s << "0\nSECTION\n2\nENTITIES\n";
    auto line = [&](Vec2 a, Vec2 b) {
      s << "0\nLINE\n8\n0\n10\n" << a.x << "\n20\n" << a.y << "\n11\n" << b.x << "\n21\n" << b.y << "\n";
    };
    auto arc = [&](Vec2 c, double from, double to) {
      s << "0\nARC\n8\n0\n10\n"
        << c.x << "\n20\n"
        << c.y << "\n40\n"
        << r << "\n50\n"
        << from << "\n51\n"
        << to << "\n";
    };
    line({0, 0}, {20, 0});
    line({20, 10}, {20, 0});
    line({20, 10}, {12, 10});
    line({12, 10}, {12, 4 + r});
    arc({10 + L / 2, 4 + r}, 270, 360);
    if (L > 0) line({10 + L / 2, 4}, {10 - L / 2, 4});
    arc({10 - L / 2, 4 + r}, 180, 270);
    line({8, 4 + r}, {8, 10});
    line({0, 10}, {8, 10});
    line({0, 10}, {0, 0});
    s << "0\nENDSEC\n0\nEOF\n";
    return s.str();
  };
  const double diag = std::hypot(20.0, 10.0);
  for (double f : {0.0, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 5e-7, 0.99e-6, 1.5e-6, 2.5e-6, 1e-5}) {
    CAPTURE(f);
    const Load l = loadText(dxf(f * diag), ".dxf");
    REQUIRE(l.error == "");
    REQUIRE(l.loaded.regions.size() == 1);
    CHECK(l.loaded.regions[0].area() == doctest::Approx(notch(f * diag).area()).epsilon(1e-9));
    checkJoints(l.loaded.regions[0]);
    const bool dropped = f > 0 && f < 1e-6;
    CHECK(l.loaded.warnings.size() == (dropped ? 1u : 0u));
    if (dropped) CHECK(l.loaded.warnings[0].find("dropped a degenerate line") != std::string::npos);
    if (dropped) CHECK(l.loaded.warnings[0].find("(LINE at line ") != std::string::npos);
  }
  // chainLoops alone: a short line whose ends both join the same vertex is dropped, not a branch.
  std::vector<std::string> warnings;
  const auto loops = io::chainLoops(
      {Line{{0, 0}, {1, 0}}, Line{{1, 0}, {1, 1e-8}}, Line{{1, 1e-8}, {0, 1}}, Line{{0, 1}, {0, 0}}}, 1e-6,
      "x", nullptr, &warnings);
  REQUIRE(loops.size() == 1);
  CHECK(loops[0].elements.size() == 3);
  CHECK(loops[0].maxGap() == 0.0);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("dropped a degenerate line (length 1e-08") == 0);
}

TEST_CASE(
    "tolerance: real self-intersections, crossings of neighbours and touching loops are still rejected") {
  CHECK(firstError({polygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), {}})
            .find("self-intersecting loop: it crosses itself") == 0);
  // A line crossing its neighbour arc (the arc dips below the line and comes back up through it).
  const Vec2 c{3, 0.2};
  const double r = distance(c, {4, 0});
  Arc dip = Arc::fromAngles(c, r, std::atan2(-0.2, 1.0), -(std::atan2(-0.2, 1.0) + 2 * kPi - 2 * kPi / 3));
  dip.start = {4, 0};
  const Loop hook{{Line{{0, 0}, {4, 0}}, dip, Line{dip.end, {0, 0}}}};
  CHECK(
      firstError({hook, {}}) ==
      "self-intersecting loop: it crosses itself at (2, 0), outer loop, element 1 and outer loop, element 2");
  // Holes touching each other and the outer loop, within the tolerance.
  const double eps = 1e-6 * std::hypot(10.0, 10.0);
  CHECK(firstError(
            {rectangle({0, 0}, {10, 10}), {circle({3, 3}, 1, false), circle({5 + 0.5 * eps, 3}, 1, false)}})
            .find("loops touch at") == 0);
  CHECK(firstError({rectangle({0, 0}, {10, 10}), {circle({9 - 0.5 * eps, 5}, 1, false)}})
            .find("loops touch at") == 0);
  // Non-adjacent elements within the tolerance of each other across a line longer than it.
  CHECK(firstError(notch(2e-6 * std::hypot(20.0, 10.0))) == "");
  Shape pinched{polygon({{0, 0}, {10, 0}, {10, 10}, {5.5, 10}, {5, 0.5 * eps}, {4.5, 10}, {0, 10}}), {}};
  CHECK(firstError(pinched).find("self-intersecting loop: it touches itself") == 0);
}
