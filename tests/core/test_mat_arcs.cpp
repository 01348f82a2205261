// The medial axis of shapes with arcs, checked by brute force (no oracle handles arcs): points along
// every branch are at distance r from the boundary and from the branch's two elements; random interior
// points lie in the Voronoi region of their nearest element. Shapes: the shipped samples, biarc
// approximated glyphs, random polygons with every edge bent into an arc, plates with round holes and
// slots, concentric and touching-tolerance circles.
#include <matmesh/approximate.hpp>
#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>
#include <matmesh/mat_sample.hpp>
#include <matmesh/validate.hpp>

#include "test_util.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

using namespace matmesh;

namespace {

double boundaryDistance(const MedialAxis& m, Vec2 x, int* nearest = nullptr, double* second = nullptr) {
  double best = std::numeric_limits<double>::infinity(), next = best;
  for (int e = 0; e < static_cast<int>(m.elements.size()); ++e) {
    const double d = distanceTo(m.elements[e], x);
    if (d < best) {
      next = best;
      best = d;
      if (nearest) *nearest = e;
    } else if (d < next) {
      next = d;
    }
  }
  if (second) *second = next;
  return best;
}

bool insidePolygon(const std::vector<Vec2>& p, Vec2 x) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i].y > x.y) != (p[j].y > x.y) &&
        x.x < (p[j].x - p[i].x) * (x.y - p[i].y) / (p[j].y - p[i].y) + p[i].x) {
      in = !in;
    }
  }
  return in;
}

// "" or the first problems found in the axis m of shape.
std::string bruteForceAxis(const Shape& shape, const MedialAxis& m, int interior_points) {
  std::ostringstream os;
  if (!m.error.empty()) return "engine error: " + m.error;
  for (const auto& p : checkMedialAxis(m)) os << "invariant: " << p << "\n";
  const double diag = shape.boundingBox().diagonal();
  const double tol = 1e-7 * diag;
  int problems = 0;
  for (int b = 0; b < static_cast<int>(m.branches.size()) && problems < 5; ++b) {
    const MaBranch& br = m.branches[b];
    for (int k = 1; k < 16; ++k) {
      const double s = k / 16.0;
      const Vec2 x = br.pointAt(s);
      const double r = br.radiusAt(s);
      const double d = boundaryDistance(m, x);
      const double da = distanceTo(m.elements[br.element_a], x), db = distanceTo(m.elements[br.element_b], x);
      if (std::abs(d - r) > tol || std::abs(da - r) > tol || std::abs(db - r) > tol) {
        os << "branch " << b << " at s " << s << " (" << x.x << ", " << x.y << "): r " << r << ", boundary "
           << d << ", its elements " << da << " and " << db << "\n";
        ++problems;
        break;
      }
    }
  }
  // Random interior points in the region of their nearest element (unless two are nearly as near).
  std::mt19937 rng(7);
  const Box box = shape.boundingBox();
  std::uniform_real_distribution<double> ux(box.min.x, box.max.x), uy(box.min.y, box.max.y);
  std::vector<std::vector<Vec2>> regions(m.regions.size());
  for (int tried = 0, done = 0; done < interior_points && tried < 100 * interior_points && problems < 5; ++tried) {
    const Vec2 x{ux(rng), uy(rng)};
    if (!shape.contains(x)) continue;
    int e = -1;
    double second = 0;
    const double d = boundaryDistance(m, x, &e, &second);
    if (second - d < 1e-4 * diag) continue;
    ++done;
    if (regions[e].empty()) regions[e] = sampleRegion(m, e, 1e-6 * diag);
    if (!insidePolygon(regions[e], x)) {
      os << "(" << x.x << ", " << x.y << ") is nearest to element " << e << " but outside its region\n";
      ++problems;
    }
  }
  return os.str();
}

std::string bruteForce(const Shape& shape, const MatParams& params = {}, int interior_points = 200) {
  return bruteForceAxis(shape, computeMedialAxis(shape, params), interior_points);
}

Loop bentPolygon(const std::vector<Vec2>& p, std::mt19937& rng, double max_bulge) {
  std::uniform_real_distribution<double> ub(-max_bulge, max_bulge);
  Loop l;
  for (size_t i = 0; i < p.size(); ++i) l.elements.push_back(Arc::fromBulge(p[i], p[(i + 1) % p.size()], ub(rng)));
  return l;
}

Loop slot(Vec2 a, Vec2 b, double w) {
  // A stadium from a to b of half-width w, clockwise (a hole).
  const Vec2 d = (b - a) / distance(a, b), n = perpLeft(d);
  Loop l;
  l.elements.push_back(Line{a + w * n, b + w * n});
  l.elements.push_back(Arc::fromBulge(b + w * n, b - w * n, -1.0));
  l.elements.push_back(Line{b - w * n, a - w * n});
  l.elements.push_back(Arc::fromBulge(a - w * n, a + w * n, -1.0));
  return l;
}

}  // namespace

TEST_CASE("mat arcs: the shipped samples and the glyph outlines pass the brute-force checks") {
  std::vector<std::string> files;
  for (const auto& f : std::filesystem::directory_iterator(MATMESH_ASSETS)) files.push_back(f.path().string());
  for (const auto& f : std::filesystem::directory_iterator(std::string(MATMESH_TEST_DATA) + "/svg")) {
    if (f.path().extension() == ".svg") files.push_back(f.path().string());
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 10);
  for (const auto& file : files) {
    const pipeline::Result prepared = test::prepareFile(file);
    REQUIRE(prepared.ok());
    for (size_t r = 0; r < prepared.regions.size(); ++r) {
      INFO(file << " region " << r);
      CHECK(bruteForce(prepared.regions[r].shape) == "");
    }
  }
}

TEST_CASE("mat arcs: a glyph's nearly tangent arcs are traced at the first tolerance") {
  // Traced depth first from the start, the branch of two of its nearly tangent arcs was traced from the
  // branch point at its far end, where their conic is too ill-conditioned to follow ("has no end"); it
  // is traced from their joint, the boundary vertices' branches coming first (nextJob in trace.cpp).
  const pipeline::Result prepared =
      test::prepareFile(std::string(MATMESH_TEST_DATA) + "/svg/glyph_Omega_survey.svg");
  REQUIRE(prepared.regions.size() == 1);
  const Shape& s = prepared.regions[0].shape;
  const MedialAxis m = computeMedialAxis(s);
  REQUIRE(m.error.empty());
  CHECK(m.tolerance == MatParams{}.merge_tolerance * s.boundingBox().diagonal());
  CHECK(checkMedialAxis(m).empty());
}

TEST_CASE("mat arcs: circles, annuli, and circles nearly touching") {
  CHECK(bruteForce(Shape{test::circle({0, 0}, 1), {}}) == "");
  CHECK(bruteForce(Shape{test::circle({0, 0}, 5), {test::circle({0, 0}, 2, false)}}) == "");
  CHECK(bruteForce(Shape{test::circle({0, 0}, 5), {test::circle({1, 0.5}, 2, false)}}) == "");
  // A hole 1e-5 of the diagonal from the outer circle.
  CHECK(bruteForce(Shape{test::circle({0, 0}, 5), {test::circle({3, 0}, 2 - 1e-4, false)}}) == "");
  Shape plate{test::rectangle({0, 0}, {10, 6}), {}};
  for (int i = 0; i < 4; ++i) plate.holes.push_back(test::circle({1.5 + 2.3 * i, 3}, 0.8, false));
  CHECK(bruteForce(plate) == "");
  Shape slots{test::rectangle({0, 0}, {10, 6}), {slot({2, 2}, {8, 2}, 0.5), slot({2, 4.2}, {8, 4.2}, 0.5)}};
  CHECK(bruteForce(slots) == "");
}

// The smallest material angle at a joint of the shape's loops (2π at a reflex cusp, 0 at a spike).
double sharpestJoint(const Shape& s) {
  std::vector<const Loop*> loops{&s.outer};
  for (const auto& h : s.holes) loops.push_back(&h);
  double sharpest = kPi;
  for (const Loop* l : loops) {
    for (size_t i = 0; i < l->elements.size(); ++i) {
      const Vec2 t0 = tangentAt(l->elements[i], 1.0), t1 = tangentAt(l->elements[(i + 1) % l->elements.size()], 0.0);
      const double material = kPi - std::atan2(cross(t0, t1), dot(t0, t1));
      sharpest = std::min({sharpest, material, 2 * kPi - material});
    }
  }
  return sharpest;
}

// Known limit, left out of the sample: two arcs meeting in a spike or reflex cusp sharper than about
// 1e-3 rad between nearly tangent circles (about 0.3 % of these shapes, e.g. seed 32 trials 803 and
// 847) end with "branch ... has no end": the bisector's sheet is not resolved there.
TEST_CASE("mat arcs: 200 random polygons with every edge bent into an arc") {
  const unsigned seed = 31;
  std::mt19937 rng(seed);
  int compared = 0, failed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::uniform_int_distribution<int> un(3, 24);
    Shape s{bentPolygon(test::randomStar(rng, un(rng), {0, 0}, 0.4, 1.0), rng, 0.4), {}};
    if (trial % 2) {
      std::vector<Vec2> hole = test::randomStar(rng, 6, {0, 0}, 0.1, 0.2);
      std::reverse(hole.begin(), hole.end());
      s.holes.push_back(bentPolygon(hole, rng, 0.3));
    }
    s = normalize(s);
    if (hasErrors(validate(s)) || sharpestJoint(s) < 0.01) continue;
    ++compared;
    const std::string diff = bruteForce(s, {}, 50);
    if (!diff.empty() && ++failed <= 5) {
      INFO("seed " << seed << " trial " << trial);
      CHECK(diff == "");
    }
  }
  CHECK(failed == 0);
  CHECK(compared > 100);
}

TEST_CASE("mat arcs: glyph pieces with nearly tangent biarc joints (a font survey's failures)") {
  // Contours cut from DejaVu glyphs (ά, ☺, Ω, ², ½, ÷, İ) whose biarc approximation has joints turning by
  // 5e-5 to 1e-3 rad between arcs of radii up to 20 times the glyph: ill-conditioned vertices whose
  // computed positions differ along the branch, and conic bisectors of nearly tangent circles.
  const char* paths[] = {
      "M962 -1012Q813 27 564 25Q316 23 207.5 -128Z",
      "M33 -746Q859 -1332 1030 -1160Q1200 -989 1200 -746Z",
      "M1487 -178Q477 -1511 782 -1511Q1085 -1511 1278 -1314Q1470 -1118 1470 -809Z",
      "M268 -782L692 -668L94 -778Q128 -809 191 -865Q535 -1170 535 -1264Q512 -1520 599 -1454Q686 -1141 355 -857Z",
      "M1431 -114L1855 0L1257 -110Q1291 -141 1354 -197Q1698 -502 1698 -596Q1675 -852 1762 -786Q1849 -473 1518 -189Z",
      // The dots of ÷ and İ: circles of 8 quadratics, 46 arcs whose centres crowd about the dot's
      // centre, nearly co-circular at the default tolerance (traced at another one).
      "M725 -1012Q725 -1068 763.5 -1106.5Q802 -1145 858 -1145Q913 -1145 952 -1106Q991 -1067 991 -1012Q991 -956 952 "
      "-917.5Q913 -879 858 -879Q801 -879 763 -917Q725 -955 725 -1012Z",
      "M406 -1886Q453 -1886 488 -1851Q523 -1816 523 -1770Q523 -1720 489.5 -1686.5Q456 -1653 406 -1653Q356 -1653 "
      "322.5 -1686.5Q289 -1720 289 -1770Q289 -1816 324 -1851Q359 -1886 406 -1886Z",
  };
  for (const char* d : paths) {
    INFO(d);
    const std::string svg = std::string("<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"") + d + "\"/></svg>";
    const io::Drawing drawing = io::readSvg(svg, "glyph.svg");
    const std::vector<Shape> regions = assembleRegions(drawing.loops, drawing.fill_rule);
    REQUIRE(regions.size() == 1);
    REQUIRE(validate(regions[0]).empty());
    std::vector<Issue> issues;
    CHECK(bruteForce(pipeline::approximateValid(normalize(regions[0]), {}, issues)) == "");
  }
}

TEST_CASE("mat arcs: nearly tangent joints of every pair of bends, convex and reflex") {
  // Two elements meeting at the origin with tangents turning by ±θ, each a convex arc, a line or a
  // concave arc, closed by three lines above (lengths differing, so that no four elements are
  // co-circular). Where two circles nearly touch at their joint, the line of centres passes √(gap·R)
  // off the joint (2e-3 in a fuzz finding at θ = 1.8e-4): the branch from the joint must run along the
  // normal that stays the bisector, not along that line.
  const double H = 1.5;
  const double bends[] = {1 / 0.7, 1 / 3.0, 0.0, -1 / 3.0, -1 / 0.7};
  int failed = 0, retried = 0, shapes = 0;
  for (double k1 : bends) {
    for (double k2 : bends) {
      for (double theta : {1e-7, 1e-5, 5e-5, 7e-5, 3e-4, 1e-3, -1e-5, -1e-3}) {
        const Vec2 o{0, 0};
        // The element ending at o, of tangent angle -θ/2 there, and the one leaving o at +θ/2.
        auto piece = [&](double k, double angle, bool ending) -> Element {
          const double L = ending ? 0.6 : 0.45;
          const Vec2 t{std::cos(angle), std::sin(angle)};
          if (k == 0) return ending ? Element{Line{o - L * t, o}} : Element{Line{o, o + L * t}};
          const Vec2 c = o + (1 / k) * perpLeft(t);
          const double at = std::atan2(o.y - c.y, o.x - c.x);
          Arc a = Arc::fromAngles(c, 1 / std::abs(k), ending ? at - k * L : at, k * L);
          (ending ? a.end : a.start) = o;
          return a;
        };
        const Element e1 = piece(k1, -theta / 2, true), e2 = piece(k2, theta / 2, false);
        const Vec2 a = startPoint(e1), b = endPoint(e2);
        Shape s;
        s.outer.elements = {e1, e2, Line{b, {b.x, H}}, Line{{b.x, H}, {a.x, H}}, Line{{a.x, H}, a}};
        INFO("bends " << k1 << ", " << k2 << ", turn " << theta);
        REQUIRE(validate(s).empty());
        ++shapes;
        const MedialAxis m = computeMedialAxis(s);
        const std::string diff = bruteForceAxis(s, m, 50);
        if (!diff.empty() && ++failed <= 5) CHECK(diff == "");
        // Traced at the first tolerance: another one would only hide a wrong bisector (at a smaller
        // one the circles no longer touch, and their exact conic is traced instead).
        if (m.tolerance != MatParams{}.merge_tolerance * s.boundingBox().diagonal() && ++retried <= 5) {
          CHECK(m.tolerance == MatParams{}.merge_tolerance * s.boundingBox().diagonal());
        }
      }
    }
  }
  CHECK(failed == 0);
  CHECK(retried == 0);
  CHECK(shapes == 200);
}

TEST_CASE("mat arcs: a convex arc collapsing at its centre from a nearly tangent joint") {
  // A convex arc of radius 0.5 from a reflex vertex a, sweeping 1 rad to a joint turning by θ into a
  // line or an arc of either sense: the branch from the joint ends at the arc's centre c, or a little
  // before it (by about θ²) where the second element is nearer than R there: on the arc's normal at a,
  // found here by bisection. Along the line of centres of nearly tangent circles, which passes about
  // R θ / 2 off the centre, the arc's distance would be that far off its radius there (a fuzz finding).
  const double H = 1.5, R = 0.5;
  int failed = 0;
  for (double k : {1 / 0.7, 1 / 3.0, 0.0, -1 / 3.0, -1 / 0.7}) {
    for (double theta : {1e-7, 1e-5, 5e-5, 7e-5, 1e-4, 3e-4, 1e-3}) {
      const Vec2 o{0, 0}, c{R * std::sin(theta / 2), R * std::cos(theta / 2)};
      const double at = std::atan2(o.y - c.y, o.x - c.x);
      Arc first = Arc::fromAngles(c, R, at - 1.0, 1.0);
      first.end = o;
      const Vec2 t{std::cos(theta / 2), std::sin(theta / 2)};
      const double length = k > 1 ? 0.84 : 0.9;
      Element second = Line{o, o + length * t};
      if (k != 0) {
        const Vec2 kc = o + (1 / k) * perpLeft(t);
        Arc a = Arc::fromAngles(kc, 1 / std::abs(k), std::atan2(o.y - kc.y, o.x - kc.x), k * length);
        a.start = o;
        second = a;
      }
      const Vec2 a = first.start, b = endPoint(second), q = a - Vec2{1, 0};
      Shape s;
      s.outer.elements = {first, second, Line{b, {b.x, H}}, Line{{b.x, H}, {q.x, H}}, Line{{q.x, H}, q}, Line{q, a}};
      INFO("bend " << k << ", turn " << theta);
      REQUIRE(validate(s).empty());
      // At u from c towards a, the arc and a are at R - u; the second element is nearer at u = 0.
      const Vec2 w = (a - c) / R;
      double lo = 0, hi = R / 2;
      for (int i = 0; i < 200; ++i) {
        const double u = (lo + hi) / 2;
        (distanceTo(second, c + u * w) < R - u ? lo : hi) = u;
      }
      const Vec2 end = c + lo * w;
      const MedialAxis m = computeMedialAxis(s);
      const std::string diff = bruteForceAxis(s, m, 50);
      const double diag = s.boundingBox().diagonal();
      bool found = false;
      for (const auto& p : m.branch_points) {
        found |= distance(p.position, end) <= 1e-8 * diag && std::abs(p.h - (R - lo)) <= 1e-8 * diag;
      }
      // Traced at the first tolerance: at a smaller one the circles no longer touch and their exact
      // conic is traced instead, which would hide a wrong bisector.
      const bool first_tolerance = m.tolerance == MatParams{}.merge_tolerance * diag;
      if ((!diff.empty() || !found || !first_tolerance) && ++failed <= 5) {
        CHECK(diff == "");
        CHECK(found);
        CHECK(first_tolerance);
      }
    }
  }
  CHECK(failed == 0);
}
