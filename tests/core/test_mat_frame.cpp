// The medial axis does not depend on where the shape lies or on its scale (issue 19, item 2): the
// survey's reproducers, small valid shapes 10^3 to 10^6 times their size from the origin that failed
// or never ended, and a seeded property test of random shapes with holes and arcs moved and scaled.
#include <doctest/doctest.h>

#include <array>
#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>
#include <matmesh/validate.hpp>
#include <sstream>

#include "test_util.hpp"

using namespace matmesh;

namespace {

// "" or where the branches' radius function differs from the distance to the boundary (brute force)
// by more than 1e-7 of the diagonal.
std::string radiusAgainstBoundary(const Shape& shape, const MedialAxis& m) {
  const double tol = 1e-7 * shape.boundingBox().diagonal();
  std::ostringstream os;
  for (size_t b = 0; b < m.branches.size(); ++b) {
    for (int k = 0; k <= 8; ++k) {
      const Vec2 x = m.branches[b].pointAt(k / 8.0);
      const double r = m.branches[b].radiusAt(k / 8.0), d = test::boundaryDistance(shape, x);
      if (std::abs(r - d) > tol) {
        os << "branch " << b << " at s " << k / 8.0 << ": r " << r << ", boundary " << d << "\n";
        break;
      }
    }
  }
  return os.str();
}

Vec2 mapped(Vec2 p, double scale, Vec2 shift) { return scale * p + shift; }

Element mapped(const Element& e, double scale, Vec2 shift) {
  if (const auto* a = std::get_if<Arc>(&e)) {
    return Arc{mapped(a->center, scale, shift), scale * a->radius, mapped(a->start, scale, shift),
               mapped(a->end, scale, shift), a->ccw};
  }
  const auto& l = std::get<Line>(e);
  return Line{mapped(l.a, scale, shift), mapped(l.b, scale, shift)};
}

Shape mapped(const Shape& s, double scale, Vec2 shift) {
  Shape out;
  for (const auto& e : s.outer.elements) out.outer.elements.push_back(mapped(e, scale, shift));
  for (const auto& h : s.holes) {
    out.holes.emplace_back();
    for (const auto& e : h.elements) out.holes.back().elements.push_back(mapped(e, scale, shift));
  }
  return out;
}

std::array<int, 5> kindCounts(const MedialAxis& m) {
  std::array<int, 5> n{};
  for (const auto& p : m.branch_points) ++n[static_cast<int>(p.kind)];
  return n;
}

// "" or how the axis m of the shape mapped by p -> scale p + shift differs from ref, the axis of the
// shape itself: the branch graph (branch points by kind, branches and Voronoi edges by their
// elements) and every branch point (position and h) within `tol` of the mapped one.
std::string sameAxisMapped(const MedialAxis& ref, const MedialAxis& m, double scale, Vec2 shift, double tol) {
  std::ostringstream os;
  if (!m.error.empty()) return "error: " + m.error;
  if (kindCounts(m) != kindCounts(ref) || m.branches.size() != ref.branches.size()) {
    os << "branch graph: " << ref.branch_points.size() << " branch points, " << ref.branches.size()
       << " branches against " << m.branch_points.size() << ", " << m.branches.size();
    return os.str();
  }
  auto pairs = [](const MedialAxis& a) {
    std::vector<std::array<int, 3>> out;
    for (const auto& b : a.branches) out.push_back({b.element_a, b.element_b, b.voronoi_edge});
    std::sort(out.begin(), out.end());
    return out;
  };
  if (pairs(m) != pairs(ref)) return "branches of other elements";
  std::vector<bool> taken(m.branch_points.size(), false);
  for (const auto& p : ref.branch_points) {
    const Vec2 x = mapped(p.position, scale, shift);
    int best = -1;
    for (size_t i = 0; i < m.branch_points.size(); ++i) {
      if (taken[i] || m.branch_points[i].kind != p.kind) continue;
      if (best < 0 ||
          distance(m.branch_points[i].position, x) < distance(m.branch_points[best].position, x)) {
        best = static_cast<int>(i);
      }
    }
    if (best < 0 || distance(m.branch_points[best].position, x) > tol ||
        std::abs(m.branch_points[best].h - scale * p.h) > tol) {
      os << kindName(p.kind) << " branch point at (" << x.x << ", " << x.y << ") h " << scale * p.h
         << " has no counterpart within " << tol;
      if (best >= 0) {
        os << " (the nearest " << distance(m.branch_points[best].position, x) << " away, h "
           << m.branch_points[best].h << ")";
      }
      return os.str();
    }
    taken[best] = true;
  }
  return "";
}

// Vertices on a grid of 2^-24 and arc centres on one of 2^-28: moved by a multiple of 2^-24 up to 2^21
// (and scaled by a power of two) they stay exact.
double snap(double v) { return std::ldexp(std::round(std::ldexp(v, 24)), -24); }
Vec2 snap(Vec2 p) { return {snap(p.x), snap(p.y)}; }

// A random shape with holes and arcs about the origin, about 2 across: a star-shaped outer loop of
// 5 to 16 vertices with some edges bent into arcs, and up to three holes at distinct points of a 3 × 3
// grid, each a circle or a star of 3 to 8 vertices with some edges bent. An edge from a to b bends
// about a centre on its perpendicular bisector, k |b - a| from its middle (k a multiple of 1/8), so
// that the centre is exact too and both ends lie on the circle to rounding, moved or not (a centre
// rounded by a move puts the ends off the circle by as much, 1e-10 of the size at 10^6 sizes from
// the origin, to which the vertex at a convex arc's centre is sensitive many times over). Not always
// valid: the caller validates.
Shape randomShape(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  auto loop = [&](std::vector<Vec2> p, double bend) {
    for (auto& v : p) v = snap(v);
    Loop l;
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2 a = p[i], b = p[(i + 1) % p.size()];
      if (a == b) continue;
      if (unit(rng) < bend) {
        const double k = (1 + static_cast<int>(16 * unit(rng))) / 8.0 * (unit(rng) < 0.5 ? -1 : 1);
        const Vec2 centre = 0.5 * (a + b) + k * perpLeft(b - a);
        // The minor arc, bulging away from the centre.
        l.elements.push_back(Arc{centre, distance(centre, a), a, b, k > 0});
      } else {
        l.elements.push_back(Line{a, b});
      }
    }
    return l;
  };
  std::uniform_int_distribution<int> n_outer(5, 16), n_hole(3, 8), n_holes(0, 3);
  Shape s;
  s.outer = loop(test::randomStar(rng, n_outer(rng), {0, 0}, 0.7, 1.0), 0.4);
  const std::vector<int> cells = test::distinctCells(rng, n_holes(rng));
  for (int c : cells) {
    const Vec2 centre = snap({0.3 * (c % 3 - 1), 0.3 * (c / 3 - 1)});
    if (unit(rng) < 0.3) {
      s.holes.push_back(test::circle(centre, snap(0.04 + 0.06 * unit(rng))));
    } else {
      s.holes.push_back(loop(test::randomStar(rng, n_hole(rng), centre, 0.04, 0.1), 0.4));
    }
  }
  return s;
}

}  // namespace

TEST_CASE("mat frame: the survey's shapes far from the origin are traced and agree with the boundary") {
  // Each failed at main 681bec9 (matmesh mat FILE, the default threshold angle): the first three with
  // "does not have them adjacent" or "already has that branch", the last ran for over 100 s. Moved
  // to the origin by a multiple of a power of two above its size (exact), each is the same axis moved.
  for (const char* name :
       {"engine_not_adjacent_offset_polygon.poly", "engine_not_adjacent_near_holes_offset1e4.poly",
        "engine_already_has_branch_near_holes_offset.poly", "timeout_hang_near_holes_row_offset1e6.poly"}) {
    INFO(name);
    const pipeline::Result loaded = test::prepareFile(std::string(MATMESH_TEST_DATA) + "/repros/" + name);
    REQUIRE(loaded.regions.size() == 1);
    const Shape& shape = loaded.regions[0].input;
    const Box box = shape.boundingBox();
    REQUIRE(norm(box.min) > 1e3 * box.diagonal());
    const MedialAxis m = computeMedialAxis(shape);
    REQUIRE(test::axisProblems(m) == "");
    CHECK(radiusAgainstBoundary(shape, m) == "");
    const double unit = std::exp2(std::ceil(std::log2(box.diagonal())) + 1);
    const Vec2 home{-unit * std::round(box.min.x / unit), -unit * std::round(box.min.y / unit)};
    const Shape at_origin = mapped(shape, 1.0, home);
    REQUIRE(norm(at_origin.boundingBox().min) < 4 * unit);
    // Computed in the same frame, the two differ only by the rounding of moving them back.
    const double rounding = 1e-15 * norm(box.min) + 1e-12 * box.diagonal();
    CHECK(sameAxisMapped(m, computeMedialAxis(at_origin), 1.0, home, rounding) == "");
  }
}

// Random shapes with holes and arcs, each moved by up to 10^6 times its size, moved and scaled by a
// power of two from 2^-20 to 2^20 (about 10^-6 to 10^6), and scaled by a factor from 10^-6 to 10^6:
// the same branch graph, and every branch point where the map puts it within 1e-9 of the diagonal.
// The first two maps are exact (see snap), so the engine alone makes any difference; the last rounds
// every coordinate (1e-16 of the size). A shape moved 10^6 times its size and scaled by any factor
// would be the shape only to 1e-10 of its size, which nearly parallel bisectors magnify beyond 1e-9.
TEST_CASE("mat frame: random shapes with holes and arcs moved and scaled have the same axis, mapped") {
  const unsigned base = 1900;
  int compared = 0, failed = 0, with_arcs = 0;
  for (unsigned k = 0; k < 400; ++k) {
    const unsigned seed = base + k;
    std::mt19937 rng(seed);
    const Shape shape = randomShape(rng);
    if (hasErrors(validate(shape))) continue;
    bool arcs = false;
    for (const Loop* l : {&shape.outer}) {
      for (const auto& e : l->elements) arcs |= std::holds_alternative<Arc>(e);
    }
    for (const auto& h : shape.holes) {
      for (const auto& e : h.elements) arcs |= std::holds_alternative<Arc>(e);
    }
    with_arcs += arcs;
    const double size = shape.boundingBox().diagonal();
    for (const double ta : {170.0, 180.0}) {
      const MatParams params{.threshold_angle_deg = ta};
      const MedialAxis ref = computeMedialAxis(shape, params);
      INFO("seed " << seed << " threshold angle " << ta);
      REQUIRE(test::axisProblems(ref) == "");
      std::uniform_real_distribution<double> exponent(-6, 6), move(-1e6, 1e6);
      std::uniform_int_distribution<int> power(-20, 20);
      for (int t = 0; t < 3; ++t) {
        const double scale = t == 0   ? 1.0
                             : t == 1 ? std::ldexp(1.0, power(rng))
                                      : std::pow(10.0, exponent(rng));
        const Vec2 shift = t == 2 ? Vec2{0.0} : scale * snap(Vec2{move(rng), move(rng)} * size);
        const Shape moved = mapped(shape, scale, shift);
        const std::string diff = sameAxisMapped(ref, computeMedialAxis(moved, params), scale, shift,
                                                1e-9 * moved.boundingBox().diagonal());
        ++compared;
        if (!diff.empty() && ++failed <= 5) {
          INFO("scale " << scale << " shift (" << shift.x << ", " << shift.y << ")");
          CHECK(diff == "");
        }
      }
    }
  }
  CHECK(failed == 0);
  CHECK(compared > 1000);
  CHECK(with_arcs > 100);
}
