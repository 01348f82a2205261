// Benchmark input families (inputs.hpp). The star polygon follows tests/core/test_util.hpp randomStar
// (sorted random angles, radius uniform in [0.3, 1] per vertex) on a 2^30 grid; the plates put one hole
// in each cell of a g×g grid.
#include "inputs.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>

namespace matmesh::bench {
namespace {

constexpr double kGrid = 1073741824.0;    // 2^30: every coordinate is an integer in [0, 2^30]
constexpr double kCurveTolerance = 1e-4;  // relative to the diagonal, as approximateCurves' default

IPoint snap(Vec2 p) {
  return {static_cast<int32_t>(std::lround(p.x)), static_cast<int32_t>(std::lround(p.y))};
}
Vec2 toVec(IPoint p) { return {static_cast<double>(p.x), static_cast<double>(p.y)}; }

Loop polygonLoop(const IntLoop& p) {
  Loop l;
  l.elements.reserve(p.size());
  for (size_t i = 0; i < p.size(); ++i) l.elements.push_back(Line{toVec(p[i]), toVec(p[(i + 1) % p.size()])});
  return l;
}

// n sorted angles in [0, 2π), consecutive ones (cyclically) at least min_gap apart. The gap keeps the
// snapped polygon star-shaped about the centre, hence simple (at radius 0.3 it is hundreds of grid units,
// far above the half-unit snapping error), and every edge longer than 2e-6 of the diagonal, above
// validate's 1e-6 touching tolerance, up to n ≈ 1.5e5; beyond, π/n (half the mean gap) is all there is
// room for, and edges that short make the polygon touch itself in validate's sense. Drawing a few extra
// angles and sampling n of them keeps the count exact; std::sample keeps their order.
std::vector<double> starAngles(size_t n, std::mt19937_64& rng) {
  const double min_gap = std::min(2e-5, kPi / static_cast<double>(n));
  std::uniform_real_distribution<double> ua(0.0, 2 * kPi);
  std::vector<double> a;
  while (a.size() < n) {
    const size_t extra = n - a.size() + n / 64 + 16;
    for (size_t i = 0; i < extra; ++i) a.push_back(ua(rng));
    std::sort(a.begin(), a.end());
    std::vector<double> kept;
    kept.reserve(a.size());
    for (double x : a) {
      if (kept.empty() || x - kept.back() >= min_gap) kept.push_back(x);
    }
    while (kept.size() > 1 && kept.back() - kept.front() > 2 * kPi - min_gap) kept.pop_back();
    a = std::move(kept);
  }
  std::vector<double> out;
  out.reserve(n);
  std::sample(a.begin(), a.end(), std::back_inserter(out), static_cast<std::ptrdiff_t>(n), rng);
  return out;
}

// The star polygon: random radii, except that a vertex whose two edges would pass within 4e-6 of the
// diagonal of each other's far end (a spike sharper than validate's 1e-6 touching tolerance allows) gets
// the mean radius of its neighbours, so that the inputs stay valid shapes (at sizes where any can be).
// Beyond n ≈ 1.5e5 random angles cannot keep the gaps long enough at radius 0.3 (see starAngles; the 10⁶
// star touched itself): the angles are then evenly spaced and the radii drawn in [0.9, 1], where the
// gaps (2π/n at radius 0.9: 2e-6 of the diagonal at 10⁶) stay above validate's touching tolerance.
IntLoop starPoints(size_t n, std::mt19937_64& rng) {
  const bool dense = kPi / static_cast<double>(n) < 2e-5;
  std::vector<double> angles;
  if (dense) {
    for (size_t i = 0; i < n; ++i) angles.push_back(2 * kPi * static_cast<double>(i) / static_cast<double>(n));
  } else {
    angles = starAngles(std::max<size_t>(n, 3), rng);
  }
  std::uniform_real_distribution<double> ur(dense ? 0.9 : 0.3, 1.0);
  const Vec2 c{kGrid / 2, kGrid / 2};
  const double scale = kGrid / 2 - 2;
  const size_t m = angles.size();
  std::vector<double> r(m);
  for (double& x : r) x = ur(rng);
  auto at = [&](size_t i) { return snap(c + scale * r[i] * Vec2{std::cos(angles[i]), std::sin(angles[i])}); };
  const double eps = 4e-6 * 2 * std::sqrt(2.0) * scale;
  auto sharp = [&](Vec2 a, Vec2 v, Vec2 b) {
    return (distance(a, v) > eps && distanceToSegment(a, v, b) < eps) ||
           (distance(b, v) > eps && distanceToSegment(b, v, a) < eps);
  };
  for (int pass = 0; pass < 4; ++pass) {
    bool changed = false;
    for (size_t i = 0; i < m; ++i) {
      const size_t prev = (i + m - 1) % m, next = (i + 1) % m;
      if (sharp(toVec(at(prev)), toVec(at(i)), toVec(at(next)))) {
        r[i] = 0.5 * (r[prev] + r[next]);
        changed = true;
      }
    }
    if (!changed) break;
  }
  IntLoop p;
  p.reserve(m);
  for (size_t i = 0; i < m; ++i) p.push_back(at(i));
  return p;
}

// Pieces of an arc of radius r sweeping |sweep| so that each chord stays within tol of it.
size_t piecesFor(double r, double sweep, double tol) {
  if (tol >= r) return 1;
  const double half = std::acos(1.0 - tol / r);  // half the angle one chord may span
  return std::max<size_t>(1, static_cast<size_t>(std::ceil(std::abs(sweep) / (2 * half))));
}

// Whether the arc stays strictly inside its wedge about c, turning one way about c all along: then the
// bent star is still star-shaped about c, hence simple. The tangent keeps at least ~6° off the ray.
bool radiallyMonotone(const Arc& a, Vec2 c) {
  for (int k = 0; k <= 8; ++k) {
    const Vec2 q = a.at(k / 8.0);
    const Vec2 radial = q - a.center;
    const Vec2 t = a.ccw ? perpLeft(radial) : -perpLeft(radial);
    const Vec2 ray = q - c;
    if (cross(ray, t) < 0.1 * norm(ray) * norm(t)) return false;
  }
  return true;
}

struct Plate {
  int g = 1;
  int32_t cell = 4;  // a multiple of 4, so cell centres and quarter cells are integers
  IntLoop outer() const {
    const int32_t s = g * cell;
    return {{0, 0}, {s, 0}, {s, s}, {0, s}};
  }
};

Plate plateFor(double holes) {
  Plate p;
  p.g = std::max(1, static_cast<int>(std::lround(std::sqrt(std::max(holes, 1.0)))));
  p.cell = static_cast<int32_t>(kGrid / p.g) & ~int32_t{3};
  return p;
}

Input star(size_t n, std::mt19937_64& rng) {
  Input in;
  in.loops.push_back(starPoints(n, rng));
  in.shape.outer = polygonLoop(in.loops[0]);
  return in;
}

Input plateSquares(size_t n) {
  const Plate plate = plateFor((static_cast<double>(n) - 4) / 4);
  Input in;
  in.loops.push_back(plate.outer());
  const int32_t q = plate.cell / 4;
  for (int i = 0; i < plate.g; ++i) {
    for (int j = 0; j < plate.g; ++j) {
      const int32_t x = i * plate.cell, y = j * plate.cell;
      in.loops.push_back({{x + q, y + q}, {x + q, y + 3 * q}, {x + 3 * q, y + 3 * q}, {x + 3 * q, y + q}});
    }
  }
  in.shape.outer = polygonLoop(in.loops[0]);
  for (size_t h = 1; h < in.loops.size(); ++h) in.shape.holes.push_back(polygonLoop(in.loops[h]));
  return in;
}

Input platePolygons(size_t n, std::mt19937_64& rng) {
  const Plate plate = plateFor((static_cast<double>(n) - 4) / 6);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Input in;
  in.loops.push_back(plate.outer());
  const double cell = plate.cell;
  for (int i = 0; i < plate.g; ++i) {
    for (int j = 0; j < plate.g; ++j) {
      // A hexagon star-shaped about a jittered centre, radius per vertex: reflex vertices happen. It
      // stays within 0.35 + 0.1·√2 < 0.5 of a cell from the cell's centre, so holes never touch.
      const Vec2 c = Vec2{i + 0.5, j + 0.5} * cell + (Vec2{u01(rng), u01(rng)} - 0.5) * 0.2 * cell;
      const double phase = 2 * kPi * u01(rng);
      IntLoop hole;
      for (int k = 0; k < 6; ++k) {
        const double a = phase + 2 * kPi * k / 6 + (u01(rng) - 0.5) * 0.5;
        const double r = (0.2 + 0.15 * u01(rng)) * cell;
        hole.push_back(snap(c + r * Vec2{std::cos(a), std::sin(a)}));
      }
      in.loops.push_back(std::move(hole));
    }
  }
  in.shape.outer = polygonLoop(in.loops[0]);
  for (size_t h = 1; h < in.loops.size(); ++h) in.shape.holes.push_back(polygonLoop(in.loops[h]));
  return in;
}

Input plateCircles(size_t n) {
  const Plate plate = plateFor(static_cast<double>(n) / 4);
  Input in;
  in.loops.push_back(plate.outer());
  in.shape.outer = polygonLoop(in.loops[0]);
  in.sampling_tolerance = kCurveTolerance * std::sqrt(2.0) * plate.g * plate.cell;
  const double r = plate.cell / 4;
  const size_t m = std::max<size_t>(3, piecesFor(r, 2 * kPi, in.sampling_tolerance));
  for (int i = 0; i < plate.g; ++i) {
    for (int j = 0; j < plate.g; ++j) {
      const Vec2 c{(i + 0.5) * plate.cell, (j + 0.5) * plate.cell};
      in.shape.holes.push_back(Loop{{Arc::circle(c, r, false)}});
      IntLoop hole;
      for (size_t k = 0; k < m; ++k) {
        const double a = 2 * kPi * static_cast<double>(k) / static_cast<double>(m);
        hole.push_back(snap(c + r * Vec2{std::cos(a), std::sin(a)}));
      }
      in.loops.push_back(std::move(hole));
    }
  }
  return in;
}

Input bentStar(size_t n, std::mt19937_64& rng) {
  const IntLoop p = starPoints(n, rng);
  const Vec2 c{kGrid / 2, kGrid / 2};
  std::uniform_real_distribution<double> ub(0.1, 0.5);
  std::bernoulli_distribution sign(0.5);
  Input in;
  in.shape.outer.elements.reserve(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = toVec(p[i]), b = toVec(p[(i + 1) % p.size()]);
    double bulge = (sign(rng) ? 1.0 : -1.0) * ub(rng);
    bool bent = false;
    for (int attempt = 0; attempt < 6 && !bent; ++attempt, bulge *= 0.5) {
      const Arc arc = Arc::fromBulge(a, b, bulge);
      if (radiallyMonotone(arc, c)) {
        in.shape.outer.elements.push_back(arc);
        bent = true;
      }
    }
    if (!bent) in.shape.outer.elements.push_back(Line{a, b});
  }
  in.sampling_tolerance = kCurveTolerance * in.shape.boundingBox().diagonal();
  IntLoop sampled;
  sampled.reserve(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    sampled.push_back(p[i]);
    const auto* arc = std::get_if<Arc>(&in.shape.outer.elements[i]);
    if (!arc) continue;
    const size_t m = piecesFor(arc->radius, arc->sweep(), in.sampling_tolerance);
    for (size_t k = 1; k < m; ++k) {
      const IPoint q = snap(arc->at(static_cast<double>(k) / static_cast<double>(m)));
      if (!(q == sampled.back())) sampled.push_back(q);
    }
  }
  in.loops.push_back(std::move(sampled));
  return in;
}

// Multiplies every coordinate by k, a power of two: exact, so the shape is the same up to the unit.
Shape scaled(Shape s, double k) {
  auto scaleLoop = [k](Loop& l) {
    for (auto& e : l.elements) {
      if (auto* line = std::get_if<Line>(&e)) {
        line->a *= k, line->b *= k;
      } else if (auto* arc = std::get_if<Arc>(&e)) {
        arc->center *= k, arc->start *= k, arc->end *= k, arc->radius *= k;
      }
    }
  };
  scaleLoop(s.outer);
  for (auto& h : s.holes) scaleLoop(h);
  return s;
}

Input generate(Family f, size_t n, std::mt19937_64& rng) {
  switch (f) {
    case Family::Star:
      return star(n, rng);
    case Family::PlateSquares:
      return plateSquares(n);
    case Family::PlatePolygons:
      return platePolygons(n, rng);
    case Family::PlateCircles:
      return plateCircles(n);
    case Family::BentStar:
      return bentStar(n, rng);
  }
  return {};
}

}  // namespace

size_t Input::elements() const {
  size_t n = shape.outer.elements.size();
  for (const auto& h : shape.holes) n += h.elements.size();
  return n;
}

size_t Input::segments() const {
  size_t n = 0;
  for (const auto& l : loops) n += l.size();
  return n;
}

const char* familyName(Family f) {
  switch (f) {
    case Family::Star:
      return "star";
    case Family::PlateSquares:
      return "plate-squares";
    case Family::PlatePolygons:
      return "plate-polygons";
    case Family::PlateCircles:
      return "plate-circles";
    case Family::BentStar:
      return "bent-star";
  }
  return "?";
}

std::vector<Family> allFamilies() {
  return {Family::Star, Family::PlateSquares, Family::PlatePolygons, Family::PlateCircles, Family::BentStar};
}

std::optional<Family> parseFamily(std::string_view name) {
  for (Family f : allFamilies()) {
    if (name == familyName(f)) return f;
  }
  return std::nullopt;
}

bool hasArcs(Family f) { return f == Family::PlateCircles || f == Family::BentStar; }

Input makeInput(Family f, size_t n, uint64_t seed, bool grid_coordinates) {
  // One stream per (family, size): changing the list of sizes or families changes no input.
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(f),
                    static_cast<uint32_t>(n)};
  std::mt19937_64 rng(seq);
  Input in = generate(f, n, rng);
  if (!grid_coordinates) {
    in.shape = scaled(std::move(in.shape), 1.0 / kGrid);
    in.sampling_tolerance /= kGrid;
  }
  return in;
}

}  // namespace matmesh::bench
