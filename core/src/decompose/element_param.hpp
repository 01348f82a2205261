// Points of a MAT element by a parameter u in [0, 1] and the foot of a point on it (its projection,
// the map of the discrete dual, 4.2.3): along a line u is linear in length, along an arc linear in angle
// (so a foot lies on the circle exactly). Shared by the decomposition and the mesh.
#pragma once

#include <algorithm>
#include <cmath>
#include <matmesh/mat.hpp>

namespace matmesh::detail {

/// Signed sweep of an arc element in radians (its sense from start to end).
inline double arcSweep(const MatElement& e) {
  const Vec2 s = e.start - e.center, t = e.end - e.center;
  double a = std::atan2(cross(s, t), dot(s, t));
  if (e.ccw && a <= 0) a += 2 * kPi;
  if (!e.ccw && a >= 0) a -= 2 * kPi;
  return a;
}

inline Vec2 elementPoint(const MatElement& e, double u) {
  if (u <= 0.0) return e.start;
  if (u >= 1.0) return e.end;
  switch (e.kind) {
    case MatElement::Kind::Line:
      return e.start + u * (e.end - e.start);
    case MatElement::Kind::ReflexVertex:
      return e.center;
    case MatElement::Kind::Arc:
      break;
  }
  const double a = std::atan2(e.start.y - e.center.y, e.start.x - e.center.x) + u * arcSweep(e);
  return e.center + e.radius * Vec2{std::cos(a), std::sin(a)};
}

/// The parameter of the foot of p on the element, clamped to [0, 1]. For an arc, the direction from
/// the centre to p (p at the centre has no foot: `direction` then gives it, e.g. the tangent of the
/// branch arriving there).
inline double footParam(const MatElement& e, Vec2 p, Vec2 direction = Vec2{0.0}) {
  switch (e.kind) {
    case MatElement::Kind::ReflexVertex:
      return 0.0;
    case MatElement::Kind::Line: {
      const Vec2 d = e.end - e.start;
      const double len2 = dot(d, d);
      return len2 > 0 ? std::clamp(dot(p - e.start, d) / len2, 0.0, 1.0) : 0.0;
    }
    case MatElement::Kind::Arc:
      break;
  }
  Vec2 v = p - e.center;
  if (dot(direction, direction) > 0) v = direction;
  const Vec2 s = e.start - e.center;
  const double sweep = arcSweep(e);
  // Angle from the start in the arc's sense, in [0, 2π); beyond the arc it is nearer one end.
  double a = std::atan2(cross(s, v), dot(s, v));
  if (sweep < 0) a = -a;
  if (a < 0) a += 2 * kPi;
  const double span = std::abs(sweep);
  if (a <= span) return a / span;
  return (a - span) < (2 * kPi - a) ? 1.0 : 0.0;
}

/// Length of the element between parameters u0 and u1.
inline double elementLength(const MatElement& e, double u0, double u1) {
  switch (e.kind) {
    case MatElement::Kind::ReflexVertex:
      return 0.0;
    case MatElement::Kind::Line:
      return std::abs(u1 - u0) * distance(e.start, e.end);
    case MatElement::Kind::Arc:
      break;
  }
  return std::abs(u1 - u0) * std::abs(arcSweep(e)) * e.radius;
}

/// ½∫ p × dp along an arc element from parameter u0 to u1 (exact): its share of the enclosed area.
double arcIntegral(const MatElement& e, double u0, double u1);
/// The area of the region bounded by the axis's elements (exact for lines and arcs).
double domainArea(const MedialAxis& axis);

}  // namespace matmesh::detail
