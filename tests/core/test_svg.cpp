// The SVG reader (io::readSvg): every path command in absolute, relative and implicit forms, number
// syntaxes, arcs against analytic end points and areas, basic shapes, transforms composed across groups,
// fill rules, ignored elements, closing of subpaths, bad input (file and line in every message), and
// DejaVu Sans glyphs against fontTools' areas (tests/data/svg/glyphs.txt, from make_glyphs.py).
#include <doctest/doctest.h>
#include <matmesh/io.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "test_util.hpp"

using namespace matmesh;

namespace {

const double kSqrt3 = std::sqrt(3.0);

std::string svgDoc(const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\">\n" + body + "\n</svg>\n";
}

// Every loop the reader gives must chain exactly: each element starts at the previous one's end.
void checkChained(const io::Drawing& d) {
  for (const auto& l : d.loops) {
    REQUIRE(!l.elements.empty());
    CHECK(l.maxGap() == 0.0);
  }
  CHECK(d.loop_origins.size() == d.loops.size());
}

io::Drawing readDoc(const std::string& doc, const Tolerances& tol = {}) {
  io::Drawing d = io::readSvg(doc, "test.svg", tol);
  checkChained(d);
  return d;
}

io::Drawing readBody(const std::string& body) { return readDoc(svgDoc(body)); }

io::Drawing readPath(const std::string& d, const std::string& attributes = "") {
  return readBody("<path " + attributes + " d=\"" + d + "\"/>");
}

Loop onlyLoop(const io::Drawing& d) {
  REQUIRE(d.loops.size() == 1);
  return d.loops[0];
}

std::vector<ElementKind> kinds(const Loop& l) {
  std::vector<ElementKind> k;
  for (const auto& e : l.elements) k.push_back(kindOf(e));
  return k;
}

double filledArea(const io::Drawing& d) {
  double a = 0;
  for (const auto& s : assembleRegions(d.loops, d.fill_rule)) a += s.area();
  return a;
}

std::string errorOf(const std::string& doc) {
  try {
    io::readSvg(doc, "test.svg");
  } catch (const io::Error& e) {
    return e.what();
  }
  return "";
}

// The message names the file and a line.
void checkNamed(const std::string& message) {
  CHECK(message.rfind("test.svg: ", 0) == 0);
  CHECK(message.find(" at line ") != std::string::npos);
  CHECK(message.find('\n') == std::string::npos);
}

bool near(Vec2 a, Vec2 b, double eps = 1e-12) { return distance(a, b) <= eps * std::max(1.0, norm(a)); }

}  // namespace

TEST_CASE("svg path: M L H V Z absolute and relative, y mirrored") {
  const Loop abs = onlyLoop(readPath("M 0 0 L 10 0 V 10 H 0 Z"));
  REQUIRE(abs.elements.size() == 4);
  CHECK(kinds(abs) == std::vector<ElementKind>(4, ElementKind::Line));
  CHECK(std::get<Line>(abs.elements[0]) == Line{{0, 0}, {10, 0}});
  CHECK(std::get<Line>(abs.elements[1]) == Line{{10, 0}, {10, -10}});
  CHECK(std::get<Line>(abs.elements[2]) == Line{{10, -10}, {0, -10}});
  CHECK(std::get<Line>(abs.elements[3]) == Line{{0, -10}, {0, 0}});  // drawn by Z
  CHECK(abs.signedArea() == doctest::Approx(-100));  // clockwise once y points up
  CHECK(onlyLoop(readPath("m 0 0 l 10 0 v 10 h -10 z")) == abs);
  CHECK(onlyLoop(readPath("M 0 0 h 10 V 10 l -10 0 Z")) == abs);
  CHECK(onlyLoop(readPath("m0 0 10 0 0 10 -10 0z")) == abs);
}

TEST_CASE("svg path: implicit repeats of every command") {
  CHECK(onlyLoop(readPath("M 0 0 10 0 10 10 0 10 z")) == onlyLoop(readPath("M0 0 L10 0 L10 10 L0 10 z")));
  CHECK(onlyLoop(readPath("m 1 1 10 0 0 10 -10 0 z")) == onlyLoop(readPath("M1 1 l10 0 l0 10 l-10 0 z")));
  CHECK(onlyLoop(readPath("M0 0 H 5 10 V 5 10 H 0 z")) == onlyLoop(readPath("M0 0 H5 H10 V5 V10 H0 z")));
  CHECK(onlyLoop(readPath("M0 0 h 5 5 v 5 5 h -10 z")) == onlyLoop(readPath("M0 0 H5 H10 V5 V10 H0 z")));
  CHECK(onlyLoop(readPath("M0 0 C 0 1 1 1 1 0 1 -1 2 -1 2 0 Z")) ==
        onlyLoop(readPath("M0 0 C 0 1 1 1 1 0 C 1 -1 2 -1 2 0 Z")));
  CHECK(onlyLoop(readPath("M0 0 c 0 1 1 1 1 0 0 -1 1 -1 1 0 Z")) ==
        onlyLoop(readPath("M0 0 C 0 1 1 1 1 0 C 1 -1 2 -1 2 0 Z")));
  CHECK(onlyLoop(readPath("M0 0 Q 1 1 2 0 3 -1 4 0 Z")) == onlyLoop(readPath("M0 0 Q 1 1 2 0 Q 3 -1 4 0 Z")));
  CHECK(onlyLoop(readPath("M0 0 Q 1 1 2 0 T 4 0 6 0 Z")) ==
        onlyLoop(readPath("M0 0 Q 1 1 2 0 T 4 0 T 6 0 Z")));
  CHECK(onlyLoop(readPath("M0 0 C 0 1 1 1 1 0 S 2 -1 2 0 3 1 3 0 Z")) ==
        onlyLoop(readPath("M0 0 C 0 1 1 1 1 0 S 2 -1 2 0 S 3 1 3 0 Z")));
  CHECK(onlyLoop(readPath("M0 0 A 5 5 0 0 1 10 0 5 5 0 0 1 0 0")) ==
        onlyLoop(readPath("M0 0 A 5 5 0 0 1 10 0 A 5 5 0 0 1 0 0")));
  CHECK(onlyLoop(readPath("M0 0 a 5 5 0 0 1 10 0 5 5 0 0 1 -10 0")) ==
        onlyLoop(readPath("M0 0 A 5 5 0 0 1 10 0 A 5 5 0 0 1 0 0")));
}

TEST_CASE("svg path: number syntaxes and separators") {
  const Loop l = onlyLoop(readPath("M-.5-.5L.5-.5.5.5-.5.5z"));
  REQUIRE(l.elements.size() == 4);
  CHECK(std::get<Line>(l.elements[0]) == Line{{-0.5, 0.5}, {0.5, 0.5}});
  CHECK(std::get<Line>(l.elements[1]) == Line{{0.5, 0.5}, {0.5, -0.5}});
  CHECK(std::get<Line>(l.elements[2]) == Line{{0.5, -0.5}, {-0.5, -0.5}});
  const Loop e = onlyLoop(readPath("M1e1,0 L 1E+1 1e1 L0,10. L+5 2.5e-1 L 0.5e-1 0Z"));
  REQUIRE(e.elements.size() == 5);
  CHECK(std::get<Line>(e.elements[0]).a == Vec2{10, 0});
  CHECK(std::get<Line>(e.elements[1]).a == Vec2{10, -10});
  CHECK(std::get<Line>(e.elements[2]).a == Vec2{0, -10});
  CHECK(std::get<Line>(e.elements[3]).a == Vec2{5, -0.25});
  CHECK(std::get<Line>(e.elements[4]).a == Vec2{0.05, 0});
  // Commas and whitespace of every kind anywhere between values; an underflowing number reads as 0.
  CHECK(onlyLoop(readPath("M,0,0,L,10,,0\t10\r\n10 ,0 10,z")) ==
        onlyLoop(readPath("M0 0 L10 0 10 10 0 10 z")));
  CHECK(onlyLoop(readPath("M0 1e-400 L10 0 10 10z")) == onlyLoop(readPath("M0 0 L10 0 10 10z")));
  CHECK(onlyLoop(readPath("M0 0.0000000001e-330 L10 0 10 10z")) == onlyLoop(readPath("M0 0 L10 0 10 10z")));
}

TEST_CASE("svg path: cubic C and smooth S reflect the previous control point") {
  const Loop l = onlyLoop(readPath("M0 0 C 1 2 3 2 4 0 S 7 -2 8 0 Z"));
  REQUIRE(kinds(l) == std::vector<ElementKind>{ElementKind::Curve, ElementKind::Curve, ElementKind::Line});
  const auto& c1 = std::get<Nurbs>(l.elements[0]);
  const auto& c2 = std::get<Nurbs>(l.elements[1]);
  CHECK(c1 == Nurbs::bezier({{0, 0}, {1, -2}, {3, -2}, {4, 0}}));
  CHECK(c2 == Nurbs::bezier({{4, 0}, {5, 2}, {7, 2}, {8, 0}}));  // (3, 2) reflected about (4, 0)
  CHECK(onlyLoop(readPath("m0 0 c 1 2 3 2 4 0 s 3 -2 4 0 z")) == l);
  // S after anything but C or S takes the current point as its first control point.
  const Loop s = onlyLoop(readPath("M0 0 L 4 0 S 7 -2 8 0 Z"));
  CHECK(std::get<Nurbs>(s.elements[1]) == Nurbs::bezier({{4, 0}, {4, 0}, {7, 2}, {8, 0}}));
  // ∫ y dx under the Bezier (0,0) (0,3) (4,3) (4,0) is 36/5.
  CHECK(std::abs(onlyLoop(readPath("M0 0 C 0 3 4 3 4 0 Z")).signedArea()) ==
        doctest::Approx(7.2).epsilon(1e-14));
}

TEST_CASE("svg path: quadratic Q and smooth T reflect the previous control point") {
  const Loop l = onlyLoop(readPath("M0 0 Q 1 2 2 0 T 4 0 T 6 0 Z"));
  REQUIRE(l.elements.size() == 4);
  CHECK(std::get<Nurbs>(l.elements[0]) == Nurbs::bezier({{0, 0}, {1, -2}, {2, 0}}));
  CHECK(std::get<Nurbs>(l.elements[1]) == Nurbs::bezier({{2, 0}, {3, 2}, {4, 0}}));
  CHECK(std::get<Nurbs>(l.elements[2]) == Nurbs::bezier({{4, 0}, {5, -2}, {6, 0}}));
  CHECK(onlyLoop(readPath("m0 0 q 1 2 2 0 t 2 0 t 2 0 z")) == l);
  const Loop t = onlyLoop(readPath("M0 0 L 2 0 T 4 2 Z"));
  CHECK(std::get<Nurbs>(t.elements[1]) == Nurbs::bezier({{2, 0}, {2, 0}, {4, -2}}));
  // A T after a C does not reflect the cubic's control point.
  const Loop ct = onlyLoop(readPath("M0 0 C 1 1 2 1 3 0 T 5 3 Z"));
  CHECK(std::get<Nurbs>(ct.elements[1]) == Nurbs::bezier({{3, 0}, {3, 0}, {5, -3}}));
  // The parabola under (0,0) (1,2) (2,0) bounds 4/3 with its chord.
  CHECK(std::abs(onlyLoop(readPath("M0 0 Q 1 2 2 0 Z")).signedArea()) ==
        doctest::Approx(4.0 / 3).epsilon(1e-14));
}

TEST_CASE("svg path: arc flags choose the arc, checked against end points, mid points and areas") {
  // r = 10 over a chord of 10: the centres are at (5, ±5√3), the small arc sweeps 60°.
  const double small = 50 * (kPi / 3 - kSqrt3 / 2), large = 100 * kPi - small;
  struct Case {
    const char* flags;
    Vec2 svg_mid;
    double area;
  };
  const Case cases[] = {{"0 1", {5, 5 * kSqrt3 - 10}, small},
                        {"0 0", {5, 10 - 5 * kSqrt3}, small},
                        {"1 1", {5, -5 * kSqrt3 - 10}, large},
                        {"1 0", {5, 5 * kSqrt3 + 10}, large}};
  for (const auto& c : cases) {
    CAPTURE(c.flags);
    const Loop l = onlyLoop(readPath(std::string("M0 0 A 10 10 0 ") + c.flags + " 10 0 Z"));
    REQUIRE(kinds(l) == std::vector<ElementKind>{ElementKind::Arc, ElementKind::Line});
    const Arc& a = std::get<Arc>(l.elements[0]);
    CHECK(a.start == Vec2{0, 0});
    CHECK(a.end == Vec2{10, 0});
    CHECK(a.radius == doctest::Approx(10).epsilon(1e-14));
    CHECK(near(a.at(0.5), {c.svg_mid.x, -c.svg_mid.y}, 1e-12));
    CHECK(std::abs(l.signedArea()) == doctest::Approx(c.area).epsilon(1e-13));
  }
  // Compact flags without separators: "a1 1 0 011 1" is rx 1, ry 1, rotation 0, flags 0 and 1, to (1, 1).
  CHECK(onlyLoop(readPath("M0 0a1 1 0 011 1L0 1z")) == onlyLoop(readPath("M0 0 a 1 1 0 0 1 1 1 L 0 1 z")));
  CHECK(onlyLoop(readPath("M0 0a1,1,0,1,1,1,1L0 1z")) == onlyLoop(readPath("M0 0 a 1 1 0 1 1 1 1 L 0 1 z")));
}

TEST_CASE("svg path: arcs with radii too small, zero, negative, rotated and elliptical") {
  // Radii too small are scaled up (F.6.6): a semicircle of radius 5 through (5, -5).
  const Loop up = onlyLoop(readPath("M0 0 A 1 1 0 0 1 10 0 Z"));
  const Arc& a = std::get<Arc>(up.elements[0]);
  CHECK(a.center == Vec2{5, 0});
  CHECK(a.radius == 5);
  CHECK(near(a.at(0.5), {5, 5}));
  CHECK(std::abs(up.signedArea()) == doctest::Approx(12.5 * kPi).epsilon(1e-14));
  // Negative radii are taken by magnitude.
  CHECK(onlyLoop(readPath("M0 0 A -1 -1 0 0 1 10 0 Z")) == up);
  // A zero radius is a line; identical end points omit the arc.
  CHECK(kinds(onlyLoop(readPath("M0 0 A 0 5 0 0 1 10 0 L 10 10 Z"))) ==
        std::vector<ElementKind>(3, ElementKind::Line));
  CHECK(kinds(onlyLoop(readPath("M0 0 L 10 0 A 5 5 0 0 1 10 0 L 10 10 Z"))) ==
        std::vector<ElementKind>(3, ElementKind::Line));
  // A circle as two half arcs: exact centre, area 25π.
  const Loop circle = onlyLoop(readPath("M -5 0 A 5 5 0 1 0 5 0 A 5 5 0 1 0 -5 0 Z"));
  REQUIRE(kinds(circle) == std::vector<ElementKind>(2, ElementKind::Arc));
  CHECK(std::get<Arc>(circle.elements[0]).center == Vec2{0, 0});
  CHECK(std::abs(circle.signedArea()) == doctest::Approx(25 * kPi).epsilon(1e-14));
  // An elliptical half arc is an exact rational curve through (10, 5).
  const Loop half = onlyLoop(readPath("M0 0 A 10 5 0 0 1 20 0 Z"));
  REQUIRE(kinds(half) == std::vector<ElementKind>{ElementKind::Curve, ElementKind::Line});
  CHECK(std::get<Nurbs>(half.elements[0]).degree == 2);
  CHECK(endPoint(half.elements[0]) == Vec2{20, 0});
  CHECK(distanceTo(half.elements[0], {10, 5}) < 1e-9);
  CHECK(std::abs(half.signedArea()) == doctest::Approx(25 * kPi).epsilon(1e-12));
  // Rotated 30°: the half ellipse between the ends of its major axis (radii 10 and 4) sweeping through -v.
  const double c30 = std::cos(kPi / 6), s30 = std::sin(kPi / 6);
  std::ostringstream d;
  d.precision(17);
  d << "M " << -10 * c30 << " " << -10 * s30 << " A 10 4 30 1 1 " << 10 * c30 << " " << 10 * s30 << " Z";
  const Loop rotated = onlyLoop(readPath(d.str()));
  CHECK(std::abs(rotated.signedArea()) == doctest::Approx(20 * kPi).epsilon(1e-9));
  CHECK(distanceTo(rotated.elements[0], {4 * s30, 4 * c30}) < 1e-9);  // θ = 270°: -v, mirrored in y
  // A quarter of the ellipse x²/4 + y² = 1 rotated 90° (so its major axis is vertical): from (0,-2) to (1,0).
  const Loop quarter = onlyLoop(readPath("M 0 -2 A 2 1 90 0 1 1 0 L 0 0 Z"));
  CHECK(std::abs(quarter.signedArea()) == doctest::Approx(kPi / 2).epsilon(1e-12));
}

TEST_CASE("svg path: arcs stay circular only under maps that keep them circular") {
  // A circular arc under a non-uniform scale is an elliptical rational curve (area scales by the det).
  const Loop squashed = onlyLoop(readPath("M0 0 A 5 5 0 0 1 10 0 Z", "transform=\"scale(2,1)\""));
  CHECK(kindOf(squashed.elements[0]) == ElementKind::Curve);
  CHECK(std::abs(squashed.signedArea()) == doctest::Approx(25 * kPi).epsilon(1e-12));
  // An elliptical arc that a scale makes circular is an exact Arc.
  const Loop round = onlyLoop(readPath("M0 0 A 10 5 0 0 1 20 0 Z", "transform=\"scale(1,2)\""));
  REQUIRE(kindOf(round.elements[0]) == ElementKind::Arc);
  CHECK(std::get<Arc>(round.elements[0]).radius == doctest::Approx(10).epsilon(1e-14));
  CHECK(std::abs(round.signedArea()) == doctest::Approx(50 * kPi).epsilon(1e-13));
  // Rotation and uniform scale keep arcs; a mirror keeps them and flips their sense.
  const Loop turned = onlyLoop(readPath("M0 0 A 5 5 0 0 1 10 0 Z", "transform=\"rotate(33) scale(3)\""));
  REQUIRE(kindOf(turned.elements[0]) == ElementKind::Arc);
  CHECK(std::abs(turned.signedArea()) == doctest::Approx(9 * 12.5 * kPi).epsilon(1e-13));
  const Loop plain = onlyLoop(readPath("M0 0 A 5 5 0 0 1 10 0 Z"));
  const Loop mirrored = onlyLoop(readPath("M0 0 A 5 5 0 0 1 10 0 Z", "transform=\"scale(-1,1)\""));
  CHECK(std::get<Arc>(mirrored.elements[0]).ccw != std::get<Arc>(plain.elements[0]).ccw);
  CHECK(mirrored.signedArea() == doctest::Approx(-plain.signedArea()));
}

TEST_CASE("svg shapes: rect, rounded rect, circle, ellipse, polygon, polyline, units") {
  const Loop r = onlyLoop(readBody(R"~(<rect x="1" y="2" width="3" height="4"/>)~"));
  CHECK(kinds(r) == std::vector<ElementKind>(4, ElementKind::Line));
  CHECK(r.boundingBox() == Box{{1, -6}, {4, -2}});
  CHECK(std::abs(r.signedArea()) == doctest::Approx(12));
  const Loop rounded = onlyLoop(readBody(R"~(<rect width="10" height="6" rx="1"/>)~"));
  CHECK(rounded.elements.size() == 8);
  CHECK(std::count_if(rounded.elements.begin(), rounded.elements.end(),
                      [](const Element& e) { return kindOf(e) == ElementKind::Arc; }) == 4);
  CHECK(std::abs(rounded.signedArea()) == doctest::Approx(60 - (4 - kPi)).epsilon(1e-13));
  CHECK(onlyLoop(readBody(R"~(<rect width="10" height="6" ry="1"/>)~")) == rounded);
  const Loop elliptic = onlyLoop(readBody(R"~(<rect width="10" height="6" rx="2" ry="1"/>)~"));
  CHECK(std::abs(elliptic.signedArea()) == doctest::Approx(60 - 2 * (4 - kPi)).epsilon(1e-12));
  // Radii are clamped to half the sides: this rect is a whole ellipse of four arcs.
  const Loop full = onlyLoop(readBody(R"~(<rect width="4" height="2" rx="5" ry="5"/>)~"));
  CHECK(full.elements.size() == 4);
  CHECK(std::abs(full.signedArea()) == doctest::Approx(2 * kPi).epsilon(1e-12));

  const Loop c = onlyLoop(readBody(R"~(<circle cx="3" cy="4" r="2"/>)~"));
  REQUIRE(kinds(c) == std::vector<ElementKind>{ElementKind::Arc});
  CHECK(std::get<Arc>(c.elements[0]).isFullCircle());
  CHECK(std::get<Arc>(c.elements[0]).center == Vec2{3, -4});
  CHECK(std::abs(c.signedArea()) == doctest::Approx(4 * kPi).epsilon(1e-14));
  const Loop e = onlyLoop(readBody(R"~(<ellipse cx="3" cy="4" rx="2" ry="1"/>)~"));
  REQUIRE(kinds(e) == std::vector<ElementKind>{ElementKind::Curve});
  CHECK(std::abs(e.signedArea()) == doctest::Approx(2 * kPi).epsilon(1e-12));

  const Loop p = onlyLoop(readBody(R"~(<polygon points="0,0 10,0 10,10"/>)~"));
  CHECK(p.elements.size() == 3);
  CHECK(std::abs(p.signedArea()) == doctest::Approx(50));
  CHECK(onlyLoop(readBody(R"~(<polyline points="0 0,10 0 10 10"/>)~")) == p);
  CHECK(onlyLoop(readBody(R"~(<polygon points="0,0 10,0 10,0 10,10 10,10"/>)~")) ==
        p);  // repeats draw nothing

  // Absolute units at 96 per inch; zero sizes draw nothing.
  CHECK(onlyLoop(readBody(R"~(<rect width="1in" height="25.4mm"/>)~")).boundingBox().size().x ==
        doctest::Approx(96));
  CHECK(onlyLoop(readBody(R"~(<rect width="72pt" height="2.54cm"/>)~")).boundingBox().size().y ==
        doctest::Approx(96));
  CHECK(readBody(R"~(<rect width="0" height="5"/><circle r="0"/><ellipse rx="1"/><circle r="1"/>)~")
            .loops.size() == 2);
}

TEST_CASE("svg transforms: each function, lists, and groups composed") {
  auto start = [](const std::string& transform) {
    const Loop l = onlyLoop(readPath("M 1 2 L 5 2 L 5 6 Z", "transform=\"" + transform + "\""));
    return startPoint(l.elements[0]);
  };
  CHECK(near(start("translate(10)"), {11, -2}));
  CHECK(near(start("translate(10,20)"), {11, -22}));
  CHECK(near(start("scale(2)"), {2, -4}));
  CHECK(near(start("scale(2 3)"), {2, -6}));
  CHECK(near(start("rotate(90)"), {-2, -1}));
  CHECK(near(start("rotate(90 5 5)"), {8, -1}));
  CHECK(near(start("skewX(45)"), {3, -2}));
  CHECK(near(start("skewY(45)"), {1, -3}));
  CHECK(near(start("matrix(1 2 3 4 5 6)"), {12, -16}));
  CHECK(near(start("translate(10,0) scale(2)"), {12, -4}));  // the rightmost applies first
  CHECK(near(start("scale(2) translate(10,0)"), {22, -4}));
  CHECK(near(start(" translate(10 0),scale(2) "), {12, -4}));
  CHECK(near(start("translate(10,0)scale(2)"), {12, -4}));
  CHECK(near(start(""), {1, -2}));

  const io::Drawing nested = readBody(R"~(
    <g transform="translate(100,0)">
      <g transform="scale(2)">
        <path transform="rotate(90)" d="M 1 2 L 5 2 L 5 6 Z"/>
      </g>
      <rect x="1" y="2" width="1" height="1"/>
    </g>
    <svg x="7" y="3"><circle cx="1" cy="1" r="1"/></svg>)~");
  REQUIRE(nested.loops.size() == 3);
  CHECK(near(startPoint(nested.loops[0].elements[0]), {96, -2}));  // rotate, then scale, then translate
  CHECK(near(startPoint(nested.loops[1].elements[0]), {101, -2}));
  CHECK(near(std::get<Arc>(nested.loops[2].elements[0]).center, {8, -4}));

  // A circle under a skew is an exact rational curve of the same area (the determinant is 1).
  const Loop skewed = onlyLoop(readBody(R"~(<g transform="skewX(30)"><circle r="2"/></g>)~"));
  CHECK(kindOf(skewed.elements[0]) == ElementKind::Curve);
  CHECK(std::abs(skewed.signedArea()) == doctest::Approx(4 * kPi).epsilon(1e-12));
  const Loop stretched = onlyLoop(readBody(R"~(<circle r="2" transform="scale(3,0.5)"/>)~"));
  CHECK(std::abs(stretched.signedArea()) == doctest::Approx(6 * kPi).epsilon(1e-12));
  const Loop scaled = onlyLoop(readBody(R"~(<circle r="2" transform="rotate(10) scale(3)"/>)~"));
  CHECK(kindOf(scaled.elements[0]) == ElementKind::Arc);
  CHECK(std::get<Arc>(scaled.elements[0]).radius == doctest::Approx(6));
  // A tiny scale is still a map, its arcs keep their sense although the determinant underflows; a
  // singular transform draws nothing.
  const Loop tiny = onlyLoop(readPath("M0 0 A 1 1 0 0 1 2 0 Z", "transform='scale(1e-200)'"));
  REQUIRE(kindOf(tiny.elements[0]) == ElementKind::Arc);
  CHECK(std::get<Arc>(tiny.elements[0]).radius / 1e-200 == doctest::Approx(1));
  CHECK(kindOf(onlyLoop(readPath("M0 0 A 1 1 0 0 1 2 0 Z", "transform='scale(1e-200 2e-200)'")).elements[0]) ==
        ElementKind::Curve);
  CHECK(std::get<Arc>(tiny.elements[0]).ccw ==
        std::get<Arc>(onlyLoop(readPath("M0 0 A 1 1 0 0 1 2 0 Z")).elements[0]).ccw);
  CHECK(readBody(R"~(<g transform="scale(0)"><rect width="1" height="1"/></g><rect width="2" height="2"/>)~")
            .loops.size() == 1);
}

TEST_CASE("svg fill rules: a ring as two subpaths under evenodd and nonzero") {
  const std::string same = "M0 0 H10 V10 H0 Z M3 3 H7 V7 H3 Z",
                    opposite = "M0 0 H10 V10 H0 Z M3 3 V7 H7 V3 Z";
  const io::Drawing evenodd = readPath(same, "fill-rule=\"evenodd\"");
  CHECK(evenodd.fill_rule == FillRule::EvenOdd);
  const auto regions = assembleRegions(evenodd.loops, evenodd.fill_rule);
  REQUIRE(regions.size() == 1);
  CHECK(regions[0].holes.size() == 1);
  CHECK(filledArea(evenodd) == doctest::Approx(84));
  CHECK(filledArea(readPath(opposite, "fill-rule=\"evenodd\"")) == doctest::Approx(84));

  const io::Drawing nonzero_same = readPath(same);  // SVG's default is nonzero
  CHECK(nonzero_same.fill_rule == FillRule::NonZero);
  CHECK(assembleRegions(nonzero_same.loops, nonzero_same.fill_rule)[0].holes.empty());
  CHECK(filledArea(nonzero_same) == doctest::Approx(100));
  const io::Drawing nonzero_opposite = readPath(opposite, "fill-rule=\"nonzero\"");
  CHECK(nonzero_opposite.fill_rule == FillRule::NonZero);
  CHECK(filledArea(nonzero_opposite) == doctest::Approx(84));

  // Inherited from groups, through CSS style declarations, with `style` winning over the attribute.
  const std::string ring = "<path d=\"" + same + "\"/>";
  CHECK(readBody("<g fill-rule=\"evenodd\"><g>" + ring + "</g></g>").fill_rule == FillRule::EvenOdd);
  CHECK(readBody("<g style=\"fill:red; FILL-RULE : evenodd !important\">" + ring + "</g>").fill_rule ==
        FillRule::EvenOdd);
  CHECK(readBody("<g fill-rule=\"evenodd\"><path fill-rule=\"inherit\" d=\"" + same + "\"/></g>").fill_rule ==
        FillRule::EvenOdd);
  CHECK(readPath(same, "fill-rule=\"evenodd\" style=\"fill-rule:nonzero\"").fill_rule == FillRule::NonZero);
  CHECK(readBody("<g style=\"fill-rule:evenodd\"><path style=\"fill-rule:nonzero\" d=\"" + same + "\"/></g>")
            .fill_rule == FillRule::NonZero);

  // One rule per drawing: the first filled element's; a filled element asking for the other one warns.
  const io::Drawing mixed = readBody("<path fill=\"none\" fill-rule=\"evenodd\" d=\"M20 0 H30 V10 Z\"/>" +
                                     ring + "<path fill-rule=\"evenodd\" d=\"M40 0 H50 V10 Z\"/>");
  CHECK(mixed.fill_rule == FillRule::NonZero);
  REQUIRE(mixed.warnings.size() == 1);
  CHECK(mixed.warnings[0].find("both fill rules") != std::string::npos);
  CHECK(mixed.warnings[0].find("line 2") != std::string::npos);
  CHECK(readBody("<path fill=\"none\" fill-rule=\"evenodd\" d=\"M20 0 H30 V10 Z\"/>").fill_rule ==
        FillRule::EvenOdd);
}

TEST_CASE("svg elements without outlines are ignored, use and line with a warning") {
  const io::Drawing d = readBody(R"~(
    <defs><path id="p" d="M0 0 H1 V1 Z"/></defs>
    <clipPath><rect width="5" height="5"/></clipPath>
    <mask><circle r="3"/></mask>
    <symbol><circle r="3"/></symbol>
    <style>path { fill: red }</style>
    <text x="0" y="0">M0 0</text>
    <metadata><rect width="1" height="1"/></metadata>
    <title>a title</title>
    <use href="#p"/>
    <line x1="0" y1="0" x2="5" y2="5"/>
    <g display="none"><rect width="9" height="9"/></g>
    <g style="display: none"><rect width="9" height="9"/></g>
    <x:path xmlns:x="urn:other" d="M0 0 H1 V1 Z"/>
    <switch><foreignObject/><rect width="2" height="2"/><rect width="3" height="3"/></switch>
    <svg:circle xmlns:svg="http://www.w3.org/2000/svg" r="1"/>
    <!-- a comment --><![CDATA[ M 0 0 ]]>
    <a><polygon points="0,0 1,0 1,1"/></a>)~");
  REQUIRE(d.loops.size() == 3);
  CHECK(d.loops[0].boundingBox() == Box{{0, -2}, {2, 0}});  // the switch's first drawable child only
  CHECK(kindOf(d.loops[1].elements[0]) == ElementKind::Arc);
  CHECK(d.loops[2].elements.size() == 3);
  REQUIRE(d.warnings.size() == 2);
  CHECK(d.warnings[0] == "use element ignored (references are not followed) at line 11");
  CHECK(d.warnings[1] == "line element ignored (it bounds no region) at line 12");
  CHECK(d.loop_origins[0] == "rect at line 16");
  // Many of one kind give one warning.
  const io::Drawing many = readBody("<use/>\n<use/>\n<use/><rect width='1' height='1'/>");
  REQUIRE(many.warnings.size() == 1);
  CHECK(many.warnings[0] == "3 use elements ignored (references are not followed), the first at line 2");
}

TEST_CASE("svg subpaths: closing by Z, by snapping within the gap tolerance, and open subpaths") {
  // Z draws the closing line only when the end is not already the start.
  CHECK(onlyLoop(readPath("M0 0 L10 0 L10 10 L0 0 Z")).elements.size() == 3);
  CHECK(onlyLoop(readPath("M0 0 L10 0 L10 10 Z")).elements.size() == 3);
  // An end within tol.gap times the drawing's diagonal of the start is snapped onto it, with or without Z.
  const Loop snapped = onlyLoop(readPath("M0 0 L10 0 L10 10 L0 1e-9"));
  CHECK(snapped.elements.size() == 3);
  CHECK(std::get<Line>(snapped.elements[2]).b == Vec2{0, 0});
  CHECK(onlyLoop(readPath("M0 0 L10 0 L10 10 L1e-9 0 Z")).elements.size() == 3);
  // Rounding in relative coordinates closes too.
  CHECK(onlyLoop(readPath("m 0.1 0.1 l 0.2 0 l 0 0.2 l -0.2 0 l 0.1 -0.1 l -0.1 -0.1")).elements.size() == 5);
  // The tolerance is relative to the whole drawing, not to the subpath.
  const std::string triangle = "<path d=\"M0 0 L1 0 L1 1 L0 0.0001\"/>";
  CHECK(readBody(triangle + "<rect x=\"-500\" y=\"-500\" width=\"1000\" height=\"1000\"/>").loops.size() ==
        2);
  const std::string open = errorOf(svgDoc(triangle));
  CHECK(open == "test.svg: open subpath (its end is 0.0001 from its start) at line 2, column 1 of d");
  Tolerances loose;
  loose.gap = 1e-3;
  CHECK(readDoc(svgDoc(triangle), loose).loops.size() == 1);
  // Later subpaths are named by the column of their moveto.
  CHECK(errorOf(svgDoc("<path d=\"M0 0 L10 0 L10 10 Z M 20 20 L 30 20\"/>")) ==
        "test.svg: open subpath (its end is 10 from its start) at line 2, column 21 of d");
  // A command after Z starts a new subpath at the closed one's start; empty subpaths are skipped.
  const io::Drawing two = readPath("M 5 5 M0 0 L10 0 L10 10 Z L 0 10 L -10 10 Z M 3 3");
  REQUIRE(two.loops.size() == 2);
  CHECK(startPoint(two.loops[1].elements[0]) == Vec2{0, 0});
  CHECK(two.loop_origins[1] == "path at line 2, column 27 of d");
}

TEST_CASE("svg bad input: each error names the file and the line") {
  struct Bad {
    std::string doc, message;
  };
  const Bad cases[] = {
      {"", "test.svg: no closed outlines found: no XML element in the document at line 1, column 1"},
      {"<svg/>", "test.svg: no closed outlines found in the svg element at line 1"},
      {"<svg>\n<text>hello</text>\n</svg>",
       "test.svg: no closed outlines found in the svg element at line 1"},
      {"<html/>", "test.svg: not an SVG document: the root element is <html> at line 1"},
      {"<svg>\n<path d='M0 0'>\n</svg>",
       "test.svg: malformed XML: start-end tags mismatch at line 3, column 3"},
      {"<svg>\n<path d='M0 0\n",
       "test.svg: malformed XML: error parsing element attribute at line 2, column 10"},
      {"<svg>\n<path\n d='M 0 0 L 10 0 X 5'/>\n</svg>",
       "test.svg: bad path data 'X' at line 2, column 14 of d"},
      {"<svg>\n<path d='L 0 0'/></svg>",
       "test.svg: path data must begin with a moveto, found 'L' at line 2, column 1 of d"},
      {"<svg>\n<path d='M 0 0 L 10'/></svg>", "test.svg: path data ends early at line 2, column 11 of d"},
      {"<svg>\n<path d='M0 0 A 1 1 0 2 1 5 5'/></svg>",
       "test.svg: bad arc flag '2' at line 2, column 14 of d"},
      {"<svg>\n<path d='M 1e999 0'/></svg>",
       "test.svg: number out of range '1e999' at line 2, column 3 of d"},
      {"<svg>\n<path d='M0 0 L 1 0 L 1 1 Z 5'/></svg>",
       "test.svg: bad path data '5' at line 2, column 20 of d"},
      {"<svg>\n<path d='M0 0 L - 1'/></svg>", "test.svg: bad number '-' at line 2, column 8 of d"},
      {"<svg>\n<path d='M NaN 0 L 1 1 Z'/></svg>", "test.svg: bad path data 'N' at line 2, column 3 of d"},
      {"<svg>\n<rect width='inf' height='1'/></svg>", "test.svg: bad length 'i' at line 2, column 1 of width"},
      {"<svg>\n<path transform='scale(nan)' d='M0 0 H1 V1 Z'/></svg>",
       "test.svg: bad transform 'n' at line 2, column 7 of transform"},
      {"<svg>\n<path d='M0 0 L 1 0 L 1 1 \x01'/></svg>",
       "test.svg: bad path data '\\x01' at line 2, column 18 of d"},
      {"<svg>\n<path transform='rotate(1 2)' d='M0 0 H1 V1 Z'/></svg>",
       "test.svg: bad transform 'rotate' with 2 arguments at line 2, column 1 of transform"},
      {"<svg>\n<g transform='translate(1) foo(1)'><path d='M0 0 H1 V1 Z'/></g></svg>",
       "test.svg: bad transform 'foo' with 1 arguments at line 2, column 14 of transform"},
      {"<svg>\n<path transform='translate(1' d='M0 0 H1 V1 Z'/></svg>",
       "test.svg: transform ends early at line 2, column 12 of transform"},
      {"<svg>\n<rect width='-1' height='1'/></svg>", "test.svg: negative width or height of rect at line 2"},
      {"<svg>\n<rect width='1' height='1' rx='-1'/></svg>", "test.svg: negative rx of rect at line 2"},
      {"<svg>\n<circle r='-1'/></svg>", "test.svg: negative r of circle at line 2"},
      {"<svg>\n<rect width='50%' height='1'/></svg>",
       "test.svg: unsupported relative unit '%' at line 2, column 3 of width"},
      {"<svg>\n<rect width='1furlong' height='1'/></svg>",
       "test.svg: bad length unit 'furlong' at line 2, column 2 of width"},
      {"<svg>\n<rect width='wide' height='1'/></svg>",
       "test.svg: bad length 'w' at line 2, column 1 of width"},
      {"<svg>\n<polygon points='0 0 1 0 1'/></svg>",
       "test.svg: odd number of coordinates in points at line 2"},
      {"<svg>\n<path transform='scale(1e300)' d='M0 0 L 1e300 0 L 0 1 Z'/></svg>",
       "test.svg: coordinates too large to represent at line 2, column 6 of d"},
      {"<svg>\n<circle transform='scale(1e300)' r='1e300'/></svg>",
       "test.svg: coordinates too large to represent at line 2"},
      {"<svg>\n<g transform='scale(1e200) scale(1e200)'><path d='M0 0 H1 V1 Z'/></g></svg>",
       "test.svg: transform too large to represent at line 2"},
      {"<svg>\n<path d='M-1e308 0 L 1e308 0 L 0 1e308 Z'/></svg>",
       "test.svg: coordinates too large for the tolerances at line 2"},
      {"<svg>\n<svg viewBox='0 0 1 1'><path d='M0 0 H1 V1 Z'/></svg></svg>",
       "test.svg: nested svg element with a viewBox is not supported at line 2"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.doc);
    const std::string m = errorOf(c.doc);
    CHECK(m == c.message);
    checkNamed(m);
  }
}

TEST_CASE("svg files: line numbers with CRLF, BOM, deep nesting, and a long path in linear time") {
  CHECK(errorOf("<svg>\r\n<g>\r\n<path d='M0 0 Q'/></g></svg>") ==
        "test.svg: path data ends early at line 3, column 7 of d");
  CHECK(readDoc("\xEF\xBB\xBF<svg><rect width='1' height='1'/></svg>").loops.size() == 1);
  // Nesting deeper than any call stack would allow, and 200000 commands in one path.
  const int depth = 200000;
  std::string deep = "<svg>";
  for (int i = 0; i < depth; ++i) deep += "<g transform='translate(1)'>";
  deep += "<rect width='1' height='1'/>";
  for (int i = 0; i < depth; ++i) deep += "</g>";
  deep += "</svg>";
  const io::Drawing d = readDoc(deep);
  CHECK(startPoint(onlyLoop(d).elements[0]).x == doctest::Approx(depth));
  std::string zigzag = "M0 0";
  for (int i = 0; i < 100000; ++i) zigzag += " l1 1 1 -1";
  zigzag += " V -10 H 0 Z";
  CHECK(onlyLoop(readPath(zigzag)).elements.size() == 200003);
}

TEST_CASE("svg glyphs: DejaVu Sans letters with holes and a word match fontTools' areas") {
  const std::string dir = std::string(MATMESH_TEST_DATA) + "/svg/";
  std::ifstream list(dir + "glyphs.txt");
  REQUIRE(list);
  int files = 0;
  for (std::string line; std::getline(list, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string file;
    size_t regions = 0, holes = 0;
    double area = 0;
    in >> file >> regions >> holes >> area;
    CAPTURE(file);
    const io::Drawing d = readDoc(io::readFile(dir + file));
    CHECK(d.fill_rule == FillRule::NonZero);
    for (const auto& l : d.loops)
      for (const auto& e : l.elements) CHECK(kindOf(e) != ElementKind::Arc);
    const auto shapes = assembleRegions(d.loops, d.fill_rule);
    CHECK(shapes.size() == regions);
    size_t hole_count = 0;
    double total = 0;
    for (const auto& s : shapes) hole_count += s.holes.size(), total += s.area();
    CHECK(hole_count == holes);
    CHECK(total == doctest::Approx(area).epsilon(1e-6));
    ++files;
  }
  CHECK(files == 6);
}

TEST_CASE("svg glyphs: upright, and a word prepares as regions in reading order") {
  // The file maps glyph units by matrix(1 0 0 -1 0 1901), so the baseline is at y = -1901 here: an
  // upright g reaches further above it (x-height) than below it (descender).
  const io::Drawing g = readDoc(io::readFile(std::string(MATMESH_TEST_DATA) + "/svg/glyph_g.svg"));
  Box box;
  for (const auto& l : g.loops) box.add(l.boundingBox());
  CHECK(box.max.y + 1901 > 2 * (-1901 - box.min.y));
  CHECK(box.min.y < -1901);

  const pipeline::Result loaded = test::prepareFile(std::string(MATMESH_TEST_DATA) + "/svg/word_Mesh.svg");
  REQUIRE(loaded.regions.size() == 4);
  CHECK(loaded.warnings.empty());
  for (size_t i = 1; i < loaded.regions.size(); ++i)
    CHECK(loaded.regions[i - 1].input.boundingBox().min.x < loaded.regions[i].input.boundingBox().min.x);
  CHECK(loaded.regions[1].input.holes.size() == 1);  // the e
}
