// Small builders shared by the core tests.
#pragma once

#include <algorithm>
#include <limits>
#include <matmesh/curves.hpp>
#include <matmesh/mat.hpp>
#include <matmesh/pipeline.hpp>
#include <matmesh/shape.hpp>
#include <matmesh/validate.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace matmesh::test {

/// Brute force, the oracle of the medial axis tests: the distance from p to the shape's nearest element.
inline double boundaryDistance(const Shape& s, Vec2 p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& e : s.outer.elements) d = std::min(d, distanceTo(e, p));
  for (const auto& h : s.holes) {
    for (const auto& e : h.elements) d = std::min(d, distanceTo(e, p));
  }
  return d;
}

inline Loop polygon(const std::vector<Vec2>& p) {
  Loop l;
  for (size_t i = 0; i < p.size(); ++i) l.elements.push_back(Line{p[i], p[(i + 1) % p.size()]});
  return l;
}

inline Loop rectangle(Vec2 lo, Vec2 hi) { return polygon({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}); }

inline Loop circle(Vec2 c, double r, bool ccw = true) { return Loop{{Arc::circle(c, r, ccw)}}; }

inline Loop regularPolygon(Vec2 c, double r, int n, double phase = 0) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i)
    p.push_back(c + r * Vec2{std::cos(phase + 2 * kPi * i / n), std::sin(phase + 2 * kPi * i / n)});
  return polygon(p);
}

/// A random star-shaped (hence simple) polygon around c with radii in [r0, r1].
inline std::vector<Vec2> randomStar(std::mt19937& rng, int n, Vec2 c, double r0, double r1) {
  std::uniform_real_distribution<double> ur(r0, r1), ua(0, 2 * kPi);
  std::vector<double> a(n);
  for (auto& x : a) x = ua(rng);
  std::sort(a.begin(), a.end());
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    if (i > 0 && a[i] - a[i - 1] < 1e-6) continue;
    const double r = ur(rng);
    p.push_back(c + r * Vec2{std::cos(a[i]), std::sin(a[i])});
  }
  return p;
}

/// The pipeline's preparation stage on a file (read, tidy, validate, normalise, approximate): per region
/// `input` with its curves, `shape` approximated, or the error.
inline pipeline::Result prepareFile(const std::string& path) {
  pipeline::Params params;
  params.until = pipeline::Stage::Prepare;
  return pipeline::run({path}, params);
}

/// An axis's error and every problem checkMedialAxis finds, one per line ("" when there are none).
inline std::string axisProblems(const MedialAxis& m) {
  std::ostringstream os;
  os << m.error;
  for (const auto& p : checkMedialAxis(m)) os << "\n" << p;
  return os.str();
}

/// `count` distinct cells of a 3 × 3 grid (0..8), drawn at random: where the random shapes put holes.
inline std::vector<int> distinctCells(std::mt19937& rng, int count) {
  std::uniform_int_distribution<int> cell(0, 8);
  std::vector<int> cells;
  while (static_cast<int>(cells.size()) < count) {
    const int c = cell(rng);
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
  }
  return cells;
}

/// The first error validate finds in s, or "".
inline std::string firstError(const Shape& s) { return matmesh::firstError(validate(s)); }

}  // namespace matmesh::test
