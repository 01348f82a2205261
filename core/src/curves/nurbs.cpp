// Rational B-spline evaluation (curves.hpp): basis functions and their first derivatives by the
// Cox-de Boor recursion (Piegl & Tiller, The NURBS Book, algorithms A2.1-A2.3), in homogeneous form.
#include <matmesh/curves.hpp>

#include <algorithm>
#include <sstream>

namespace matmesh {
namespace {

// Knot span index s with knots[s] <= t < knots[s+1] inside the domain (or knots[s] < t <= knots[s+1]
// when from_left), clamped to the domain's first and last nonempty spans.
size_t findSpan(const Nurbs& c, double t, bool from_left) {
  const size_t p = c.degree, n = c.points.size();
  const auto& k = c.knots;
  if (t >= k[n]) from_left = true;
  if (t <= k[p]) from_left = false;
  size_t lo = p, hi = n;  // answer in [p, n-1]
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    if (from_left ? t <= k[mid] : t < k[mid]) hi = mid; else lo = mid;
  }
  return lo;
}

// Nonzero basis functions N[0..p] and derivatives dN[0..p] at t on span s.
void basis(const Nurbs& c, size_t s, double t, double* N, double* dN) {
  const int p = c.degree;
  const auto& U = c.knots;
  double left[32], right[32], ndu[33][33];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - U[s + 1 - j];
    right[j] = U[s + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
      const double tmp = ndu[j][r] == 0.0 ? 0.0 : ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * tmp;
      saved = left[j - r] * tmp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) N[j] = ndu[j][p];
  for (int r = 0; r <= p; ++r) {
    double d = 0.0;
    if (p > 0) {
      if (r >= 1 && ndu[p][r - 1] != 0.0) d += ndu[r - 1][p - 1] / ndu[p][r - 1];
      if (r <= p - 1 && ndu[p][r] != 0.0) d -= ndu[r][p - 1] / ndu[p][r];
      d *= p;
    }
    dN[r] = d;
  }
}

struct Homogeneous {
  Vec2 a{0.0}, da{0.0};
  double w = 0.0, dw = 0.0;
};

Homogeneous evaluate(const Nurbs& c, double t, bool from_left) {
  const size_t s = findSpan(c, t, from_left);
  double N[33], dN[33];
  basis(c, s, t, N, dN);
  Homogeneous h;
  for (int j = 0; j <= c.degree; ++j) {
    const size_t i = s - c.degree + j;
    const double w = c.weights[i];
    h.a += N[j] * w * c.points[i];
    h.da += dN[j] * w * c.points[i];
    h.w += N[j] * w;
    h.dw += dN[j] * w;
  }
  return h;
}

}  // namespace

Nurbs Nurbs::bezier(std::vector<Vec2> control_points) {
  Nurbs n;
  n.degree = static_cast<int>(control_points.size()) - 1;
  n.weights.assign(control_points.size(), 1.0);
  n.knots.assign(n.degree + 1, 0.0);
  n.knots.insert(n.knots.end(), n.degree + 1, 1.0);
  n.points = std::move(control_points);
  return n;
}

Vec2 Nurbs::at(double t) const {
  // The clamped ends are exact control points; keep them exact so loops close.
  if (t <= t0() && knots[0] == knots[degree]) return points.front();
  if (t >= t1() && knots.back() == knots[points.size()]) return points.back();
  const Homogeneous h = evaluate(*this, t, false);
  return h.a / h.w;
}

Vec2 Nurbs::derivative(double t, bool from_left) const {
  const Homogeneous h = evaluate(*this, t, from_left);
  return (h.da - h.dw * (h.a / h.w)) / h.w;
}

std::vector<double> Nurbs::spanBreaks() const {
  std::vector<double> b;
  for (size_t i = degree; i <= points.size(); ++i)
    if (b.empty() || knots[i] > b.back()) b.push_back(knots[i]);
  return b;
}

bool Nurbs::isClamped() const {
  const double a = knots[degree], b = knots[points.size()];
  for (int i = 0; i < degree; ++i)
    if (knots[i] != a || knots[knots.size() - 1 - i] != b) return false;
  return true;
}

namespace {

// Inserts knot u once (Boehm's algorithm on homogeneous control points).
void insertKnot(Nurbs& c, double u) {
  const int p = c.degree;
  const size_t k = findSpan(c, u, false);
  std::vector<Vec2> hp(c.points.size());
  for (size_t i = 0; i < hp.size(); ++i) hp[i] = c.points[i] * c.weights[i];
  std::vector<Vec2> np;
  std::vector<double> nw;
  for (size_t i = 0; i <= c.points.size(); ++i) {
    if (i + p <= k) {
      np.push_back(hp[i]), nw.push_back(c.weights[i]);
    } else if (i > k) {
      np.push_back(hp[i - 1]), nw.push_back(c.weights[i - 1]);
    } else {
      const double den = c.knots[i + p] - c.knots[i];
      const double a = den > 0 ? (u - c.knots[i]) / den : 0.0;
      np.push_back(a * hp[i] + (1 - a) * hp[i - 1]);
      nw.push_back(a * c.weights[i] + (1 - a) * c.weights[i - 1]);
    }
  }
  for (size_t i = 0; i < np.size(); ++i) np[i] /= nw[i];
  c.points = std::move(np);
  c.weights = std::move(nw);
  c.knots.insert(c.knots.begin() + static_cast<long>(k) + 1, u);
}

// Clamps the start: u = t0 gets multiplicity p, then the control points before it are dropped.
void clampStart(Nurbs& c) {
  const int p = c.degree;
  const double u = c.t0();
  int s = static_cast<int>(std::count(c.knots.begin(), c.knots.end(), u));
  for (; s < p; ++s) insertKnot(c, u);
  // Knots [first, first + p) equal u; the curve starts at control point `first - 1`... expressed in the
  // knot layout: keep knots from first - 1 on, with that knot set to u too.
  const size_t first = static_cast<size_t>(std::find(c.knots.begin(), c.knots.end(), u) - c.knots.begin());
  const size_t drop = first + s - 1 - p;  // index of the control point that is the start
  c.points.erase(c.points.begin(), c.points.begin() + static_cast<long>(drop));
  c.weights.erase(c.weights.begin(), c.weights.begin() + static_cast<long>(drop));
  c.knots.erase(c.knots.begin(), c.knots.begin() + static_cast<long>(drop));
  c.knots.front() = u;
}

Nurbs reversedCurve(const Nurbs& c) { return std::get<Nurbs>(reversed(Element{c})); }

}  // namespace

Nurbs Nurbs::clamped() const {
  Nurbs c = *this;
  clampStart(c);
  c = reversedCurve(c);
  clampStart(c);
  return reversedCurve(c);
}

std::string Nurbs::check() const {
  std::ostringstream why;
  if (degree < 1 || degree > 31) why << "curve degree " << degree << " outside 1..31";
  else if (points.size() < size_t(degree) + 1) why << "curve of degree " << degree << " needs at least " << degree + 1 << " control points, has " << points.size();
  else if (weights.size() != points.size()) why << "curve has " << weights.size() << " weights for " << points.size() << " control points";
  else if (knots.size() != points.size() + degree + 1) why << "curve has " << knots.size() << " knots, needs " << points.size() + degree + 1;
  else {
    for (size_t i = 0; i < points.size(); ++i) {
      if (!isFinite(points[i])) { why << "control point " << i << " is not finite"; break; }
      if (!(weights[i] > 0.0) || !std::isfinite(weights[i])) { why << "weight " << i << " is not positive and finite"; break; }
    }
    if (why.str().empty()) {
      for (size_t i = 0; i < knots.size(); ++i) {
        if (!std::isfinite(knots[i])) { why << "knot " << i << " is not finite"; break; }
        if (i > 0 && knots[i] < knots[i - 1]) { why << "knots decrease at knot " << i; break; }
      }
    }
    if (why.str().empty() && !(t1() > t0())) why << "curve has an empty knot domain";
  }
  return why.str();
}

}  // namespace matmesh
