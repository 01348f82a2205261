// Exact circular arcs (curves.hpp). The end points are stored, not derived, so that loops close
// exactly; angles are derived from them.
#include <matmesh/curves.hpp>

namespace matmesh {

Arc Arc::fromAngles(Vec2 center, double radius, double a0, double sweep) {
  Arc a;
  a.center = center;
  a.radius = radius;
  a.ccw = sweep > 0;
  a.start = center + radius * Vec2{std::cos(a0), std::sin(a0)};
  if (std::abs(sweep) >= 2 * kPi) {
    a.end = a.start;
  } else {
    const double a1 = a0 + sweep;
    a.end = center + radius * Vec2{std::cos(a1), std::sin(a1)};
  }
  return a;
}

Arc Arc::circle(Vec2 center, double radius, bool ccw) {
  return fromAngles(center, radius, 0.0, ccw ? 2 * kPi : -2 * kPi);
}

Arc Arc::fromBulge(Vec2 p0, Vec2 p1, double bulge) {
  const Vec2 chord = p1 - p0;
  const double len = norm(chord);
  // Signed distance from the chord's midpoint to the centre, positive to the left of p0→p1.
  const double d = 0.5 * len * (1.0 - bulge * bulge) / (2.0 * bulge);
  Arc a;
  a.center = 0.5 * (p0 + p1) + perpLeft(chord / len) * d;
  a.radius = distance(a.center, p0);
  a.start = p0;
  a.end = p1;
  a.ccw = bulge > 0;
  return a;
}

Arc Arc::fromTangent(Vec2 p0, Vec2 t0, Vec2 p1) {
  const Vec2 n = perpLeft(t0 / norm(t0));
  const Vec2 c = p1 - p0;
  const double s = dot(c, c) / (2.0 * dot(c, n));
  Arc a;
  a.center = p0 + s * n;
  a.radius = std::abs(s);
  a.start = p0;
  a.end = p1;
  a.ccw = s > 0;
  return a;
}

double Arc::startAngle() const { return std::atan2(start.y - center.y, start.x - center.x); }

double Arc::sweep() const {
  if (isFullCircle()) return ccw ? 2 * kPi : -2 * kPi;
  const Vec2 s = start - center, e = end - center;
  double a = std::atan2(cross(s, e), dot(s, e));  // (-π, π]
  if (ccw && a <= 0) a += 2 * kPi;
  if (!ccw && a >= 0) a -= 2 * kPi;
  return a;
}

Vec2 Arc::at(double t) const {
  if (t <= 0.0) return start;
  if (t >= 1.0) return end;
  const double a = startAngle() + t * sweep();
  return center + radius * Vec2{std::cos(a), std::sin(a)};
}

Nurbs ellipticalArc(Vec2 c, Vec2 u, Vec2 v, double a0, double sweep) {
  sweep = std::clamp(sweep, -2 * kPi, 2 * kPi);
  const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / (kPi / 2) - 1e-12)));
  const double step = sweep / pieces;
  const double w = std::cos(step / 2);
  auto on = [&](double t) { return c + std::cos(t) * u + std::sin(t) * v; };
  Nurbs n;
  n.degree = 2;
  n.knots = {0, 0, 0};
  for (int i = 0; i < pieces; ++i) {
    const double ta = a0 + i * step, tm = ta + step / 2;
    if (i == 0) n.points.push_back(on(ta)), n.weights.push_back(1.0);
    n.points.push_back(c + (std::cos(tm) * u + std::sin(tm) * v) / w);
    n.weights.push_back(w);
    n.points.push_back(i + 1 == pieces ? on(a0 + sweep) : on(ta + step));
    n.weights.push_back(1.0);
    const double k = i + 1;
    if (i + 1 < pieces) n.knots.insert(n.knots.end(), {k, k});
  }
  n.knots.insert(n.knots.end(), {double(pieces), double(pieces), double(pieces)});
  if (std::abs(sweep) >= 2 * kPi) n.points.back() = n.points.front();
  return n;
}

Nurbs arcToNurbs(const Arc& a) {
  Nurbs n = ellipticalArc(a.center, {a.radius, 0.0}, {0.0, a.radius}, a.startAngle(), a.sweep());
  n.points.front() = a.start;
  n.points.back() = a.end;
  return n;
}

}  // namespace matmesh
