// Planar geometry primitives shared by every stage: points, boxes, predicates.
//
// Conventions (DESIGN.md): double everywhere, points are glm::dvec2, angles in radians unless a name
// says `Deg`, counter-clockwise is positive. Tolerances are relative to a shape's bounding-box diagonal;
// the functions here take absolute tolerances that callers derive from that diagonal.
#pragma once

#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace matmesh {

using Vec2 = glm::dvec2;

constexpr double kPi = 3.14159265358979323846;

inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
// sqrt(x² + y²) where it can neither overflow nor underflow (std::hypot costs several times more, and
// the medial axis takes millions of distances); hypot beyond.
inline double norm(Vec2 a) {
  const double s = a.x * a.x + a.y * a.y;
  return s < 1e300 && (s > 1e-300 || (a.x == 0 && a.y == 0)) ? std::sqrt(s) : std::hypot(a.x, a.y);
}
inline double distance(Vec2 a, Vec2 b) { return norm(b - a); }
inline Vec2 perpLeft(Vec2 a) { return {-a.y, a.x}; }
inline bool isFinite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }

/// Axis-aligned bounding box; empty until a point is added.
struct Box {
  Vec2 min{std::numeric_limits<double>::infinity()};
  Vec2 max{-std::numeric_limits<double>::infinity()};

  bool empty() const { return min.x > max.x || min.y > max.y; }
  void add(Vec2 p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y)};
  }
  void add(const Box& b) {
    if (!b.empty()) {
      add(b.min);
      add(b.max);
    }
  }
  Vec2 size() const { return empty() ? Vec2{0.0} : max - min; }
  double diagonal() const { return norm(size()); }
  bool overlaps(const Box& b, double eps = 0.0) const {
    return !(b.min.x > max.x + eps || b.max.x < min.x - eps || b.min.y > max.y + eps || b.max.y < min.y - eps);
  }
  bool operator==(const Box&) const = default;
};

/// Sign of the turn a→b→c: +1 left (counter-clockwise), -1 right, 0 collinear. Exact (barring
/// underflow): a floating-point filter, then an exact expansion where the filter cannot decide.
int orient(Vec2 a, Vec2 b, Vec2 c);

/// Closest point to p on the closed segment [a, b]. Inline: the medial axis takes millions.
inline Vec2 closestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  if (len2 == 0.0) return a;
  const double t = std::clamp(dot(p - a, d) / len2, 0.0, 1.0);
  return a + t * d;
}

/// Distance from p to the closed segment [a, b].
inline double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) { return distance(p, closestOnSegment(p, a, b)); }

/// Normalises an angle to [0, 2π).
double normalizeAngle(double a);

}  // namespace matmesh
