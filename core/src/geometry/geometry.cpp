// Planar predicates and small helpers (geometry.hpp).
#include <matmesh/geometry.hpp>

namespace matmesh {

int orient(Vec2 a, Vec2 b, Vec2 c) {
  const double l = (b.x - a.x) * (c.y - a.y);
  const double r = (b.y - a.y) * (c.x - a.x);
  const double det = l - r;
  // Shewchuk's static filter bound for orient2d: beyond it the sign of the double result is right.
  const double bound = 3.3306690738754716e-16 * (std::abs(l) + std::abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  const long double dl = (static_cast<long double>(b.x) - a.x) * (static_cast<long double>(c.y) - a.y);
  const long double dr = (static_cast<long double>(b.y) - a.y) * (static_cast<long double>(c.x) - a.x);
  const long double d = dl - dr;
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

Vec2 closestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  if (len2 == 0.0) return a;
  const double t = std::clamp(dot(p - a, d) / len2, 0.0, 1.0);
  return a + t * d;
}

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) { return distance(p, closestOnSegment(p, a, b)); }

double normalizeAngle(double a) {
  a = std::fmod(a, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a >= 2 * kPi ? 0.0 : a;
}

}  // namespace matmesh
