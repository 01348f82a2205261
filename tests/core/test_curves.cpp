// Boundary elements: arcs from their factories, NURBS evaluation, lengths and areas against closed forms.
#include <doctest/doctest.h>
#include <matmesh/curves.hpp>
#include <matmesh/shape.hpp>

#include <random>

using namespace matmesh;

TEST_CASE("curves: arc factories agree on end points, sense and sweep") {
  const Arc q = Arc::fromAngles({1, 2}, 3, 0, kPi / 2);
  CHECK(q.ccw);
  CHECK(q.sweep() == doctest::Approx(kPi / 2));
  CHECK(q.end.x == doctest::Approx(1));
  CHECK(q.end.y == doctest::Approx(5));
  const Arc b = Arc::fromBulge({0, 0}, {2, 0}, 1.0);  // bulge 1: a half circle, counter-clockwise
  CHECK(b.radius == doctest::Approx(1));
  CHECK(b.center.x == doctest::Approx(1));
  CHECK(std::abs(b.center.y) < 1e-12);
  CHECK(b.sweep() == doctest::Approx(kPi));
  CHECK(b.at(0.5).y == doctest::Approx(-1));  // counter-clockwise from (0,0) to (2,0) passes below
  const Arc t = Arc::fromTangent({0, 0}, {1, 0}, {1, 1});
  CHECK(t.ccw);
  CHECK(t.radius == doctest::Approx(1));
  CHECK(t.sweep() == doctest::Approx(kPi / 2));
  const Arc big = Arc::fromAngles({0, 0}, 1, 0, -1.5 * kPi);
  CHECK(big.sweep() == doctest::Approx(-1.5 * kPi));
  const Arc c = Arc::circle({0, 0}, 2);
  CHECK(c.isFullCircle());
  CHECK(length(c) == doctest::Approx(4 * kPi));
  CHECK(areaContribution(c) == doctest::Approx(4 * kPi));
}

TEST_CASE("curves: bounding box of an arc includes the axis extremes it passes") {
  const Box b = boundingBox(Arc::fromAngles({0, 0}, 1, kPi / 4, kPi));
  CHECK(b.max.y == doctest::Approx(1));
  CHECK(b.min.x == doctest::Approx(-1));
  CHECK(b.max.x == doctest::Approx(std::cos(kPi / 4)));
}

TEST_CASE("curves: a NURBS circle lies on the circle and has the circle's area and length") {
  const Nurbs n = arcToNurbs(Arc::circle({3, -1}, 2));
  for (int i = 0; i <= 100; ++i) {
    const double t = n.t0() + (n.t1() - n.t0()) * i / 100.0;
    CHECK(distance(n.at(t), {3, -1}) == doctest::Approx(2).epsilon(1e-12));
  }
  CHECK(areaContribution(n) == doctest::Approx(4 * kPi).epsilon(1e-10));
  CHECK(length(n) == doctest::Approx(4 * kPi).epsilon(1e-10));
  CHECK(n.check().empty());
}

TEST_CASE("curves: Bezier evaluation matches the Bernstein form; derivative matches differences") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec2> p(4);
    for (auto& q : p) q = {u(rng), u(rng)};
    const Nurbs b = Nurbs::bezier(p);
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
      const double s = 1 - t;
      const Vec2 ref = s * s * s * p[0] + 3 * s * s * t * p[1] + 3 * s * t * t * p[2] + t * t * t * p[3];
      CHECK(distance(b.at(t), ref) < 1e-12);
      const Vec2 dref = 3 * s * s * (p[1] - p[0]) + 6 * s * t * (p[2] - p[1]) + 3 * t * t * (p[3] - p[2]);
      CHECK(distance(b.derivative(t, t == 1.0), dref) < 1e-10);
    }
  }
}

TEST_CASE("curves: reversing keeps the point set and negates the area contribution") {
  const Nurbs b = Nurbs::bezier({{0, 0}, {1, 2}, {3, -1}, {4, 1}});
  const Element r = reversed(b);
  CHECK(areaContribution(r) == doctest::Approx(-areaContribution(b)));
  for (double t : {0.0, 0.25, 0.5, 1.0}) CHECK(distance(pointAt(r, t), pointAt(b, 1 - t)) < 1e-12);
  const Arc a = Arc::fromAngles({0, 0}, 2, 0.3, 2.0);
  CHECK(areaContribution(reversed(a)) == doctest::Approx(-areaContribution(a)));
}

TEST_CASE("curves: a shear turns an arc into an exact rational curve, a rotation keeps it an arc") {
  const Arc a = Arc::fromAngles({1, 1}, 1, 0, kPi);
  const double c = std::cos(0.7), s = std::sin(0.7);
  CHECK(kindOf(transformed(a, c, -s, s, c, {2, 0})) == ElementKind::Arc);
  const Element mirrored = transformed(a, 1, 0, 0, -1, {0, 0});
  REQUIRE(kindOf(mirrored) == ElementKind::Arc);
  CHECK_FALSE(std::get<Arc>(mirrored).ccw);
  const Element sheared = transformed(a, 1, 0.5, 0, 1, {0, 0});
  REQUIRE(kindOf(sheared) == ElementKind::Curve);
  // The sheared half-disc keeps its area (det = 1).
  const double half_disc = areaContribution(a) + areaContribution(Line{a.end, a.start});
  CHECK(areaContribution(sheared) + areaContribution(Line{endPoint(sheared), startPoint(sheared)}) ==
        doctest::Approx(half_disc).epsilon(1e-9));
}

TEST_CASE("curves: distance to elements against dense sampling") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  const std::vector<Element> elements{Line{{0, 0}, {2, 1}}, Arc::fromAngles({0, 0}, 1.5, 0.5, 2.5),
                                      Arc::fromAngles({1, 0}, 1, 1, -4), Nurbs::bezier({{0, 0}, {1, 3}, {2, -3}, {3, 0}})};
  for (const auto& e : elements)
    for (int k = 0; k < 40; ++k) {
      const Vec2 p{u(rng), u(rng)};
      double brute = 1e300;
      for (int i = 0; i <= 20000; ++i) brute = std::min(brute, distance(p, pointAt(e, i / 20000.0)));
      CHECK(distanceTo(e, p) == doctest::Approx(brute).epsilon(1e-6));
    }
}

TEST_CASE("curves: clamping an unclamped rational B-spline keeps the curve and makes its ends control points") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4, 4), w(0.5, 2);
  for (int degree = 1; degree <= 4; ++degree) {
    Nurbs c;
    c.degree = degree;
    for (int i = 0; i < 7; ++i) c.points.push_back({u(rng), u(rng)}), c.weights.push_back(w(rng));
    for (int i = 0; i < 7 + degree + 1; ++i) c.knots.push_back(i * 0.5);
    REQUIRE(c.check().empty());
    CHECK_FALSE(c.isClamped());
    const Nurbs k = c.clamped();
    CAPTURE(degree);
    CHECK(k.check().empty());
    CHECK(k.isClamped());
    CHECK(distance(k.points.front(), c.at(c.t0())) < 1e-12);
    CHECK(distance(k.points.back(), c.at(c.t1())) < 1e-12);
    for (int i = 0; i <= 50; ++i) {
      const double t = c.t0() + (c.t1() - c.t0()) * i / 50.0;
      CHECK(distance(k.at(t), c.at(t)) < 1e-12);
    }
    Element e = c;
    setStartPoint(e, {9, 9});
    CHECK(startPoint(e) == Vec2{9, 9});
    CHECK(distance(endPoint(e), c.at(c.t1())) < 1e-12);
  }
}
