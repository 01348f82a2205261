// Planar predicates and small helpers (geometry.hpp).
#include <matmesh/geometry.hpp>

namespace matmesh {

namespace {

// a + b = s + e exactly (Knuth's branch-free TwoSum).
void twoSum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a, av = s - bv;
  e = (a - av) + (b - bv);
}

}  // namespace

int orient(Vec2 a, Vec2 b, Vec2 c) {
  const double l = (b.x - a.x) * (c.y - a.y);
  const double r = (b.y - a.y) * (c.x - a.x);
  const double det = l - r;
  // Shewchuk's static filter bound for orient2d: beyond it the sign of the double result is right.
  const double bound = 3.3306690738754716e-16 * (std::abs(l) + std::abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  // A zero difference in each product (a repeated point, an axis-parallel pair): exactly collinear.
  if ((b.x == a.x || c.y == a.y) && (b.y == a.y || c.x == a.x)) return 0;
  // Exactly: each difference is the sum of two doubles, each product of parts the sum of two (fma);
  // the 16 terms are summed into a nonoverlapping expansion (Shewchuk's Grow-Expansion), whose largest
  // nonzero component has the sign of the sum.
  double bx[2], cy[2], by[2], cx[2];
  twoSum(b.x, -a.x, bx[0], bx[1]);
  twoSum(c.y, -a.y, cy[0], cy[1]);
  twoSum(b.y, -a.y, by[0], by[1]);
  twoSum(c.x, -a.x, cx[0], cx[1]);
  double h[16];
  int m = 0;
  auto grow = [&](double q) {
    for (int k = 0; k < m; ++k) twoSum(q, h[k], q, h[k]);
    h[m++] = q;
  };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double p = bx[i] * cy[j], q = by[i] * cx[j];
      grow(p), grow(std::fma(bx[i], cy[j], -p));
      grow(-q), grow(-std::fma(by[i], cx[j], -q));
    }
  while (m > 0 && h[m - 1] == 0) --m;
  return m == 0 ? 0 : (h[m - 1] > 0 ? 1 : -1);
}

double normalizeAngle(double a) {
  a = std::fmod(a, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a >= 2 * kPi ? 0.0 : a;
}

}  // namespace matmesh
