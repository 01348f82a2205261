// Sites, exact bisectors and the equidistant-point solver (Gursoy & Patrikalakis 3.2: MA branches are
// lines and conics; intermediate branch points are intersections of the branches of a triplet, initial
// ones tangent points of two elements). See sites.hpp for the conventions.
#include "sites.hpp"

#include <cmath>
#include <limits>

namespace matmesh::mat {
namespace {

Vec2 unit(Vec2 v) { return v / norm(v); }

// The unit normal into the material at a point q of a circular site's curve: dist grows along it.
Vec2 materialNormal(const Site& s, Vec2 q) { return static_cast<double>(s.sigma) * unit(q - s.p); }

// The normal line at q, r = t: the bisector of a site and a point lying on its curve.
Bisector normalLine(Vec2 q, Vec2 d) {
  Bisector b;
  b.curve.kind = MaCurve::Kind::Line;
  b.curve.origin = q;
  b.curve.direction = d;
  b.r = {RadiusFunction::Of::T, 0.0, 1.0, 0.0};
  b.ok = true;
  return b;
}

// Bisector of a circular site a (the focus) and a line b: sigma_a (ρ - R_a) = n·x - m.
Bisector circleLine(const Site& a, const Site& b, double tol) {
  const double num = a.sigma * a.radius + b.dist(a.p);
  if (std::abs(num) <= tol) return normalLine(a.p - b.n * b.dist(a.p), b.n);
  Bisector out;
  if ((a.sigma > 0) != (num > 0)) return out;
  out.curve.kind = MaCurve::Kind::Parabola;
  out.curve.origin = a.p;
  out.curve.num = num;
  out.curve.den0 = a.sigma;
  out.curve.den1 = -1.0;
  out.curve.axis = std::atan2(b.n.y, b.n.x);
  out.r = {RadiusFunction::Of::Rho, -a.sigma * a.radius, static_cast<double>(a.sigma), 0.0};
  out.ok = true;
  return out;
}

// Bisector of two circular sites, focus a: |x - c_b| = s ρ + k with s = σ_a σ_b, k = R_b - s R_a.
Bisector circleCircle(const Site& a, const Site& b, double tol) {
  Bisector out;
  const Vec2 w = b.p - a.p;
  const double D = norm(w);
  const int s = a.sigma * b.sigma;
  const double k = b.radius - s * a.radius;
  if (D <= tol && a.radius <= tol && b.radius <= tol) return out;
  if (std::abs(D - std::abs(k)) <= tol && D > tol) {
    // The two curves touch (a point on a circle, or a G1 joint of arcs): the common normal there.
    const Vec2 u = w / D;
    Vec2 q = a.p + a.radius * u;
    if (std::abs(distance(q, b.p) - b.radius) > std::abs(distance(a.p - a.radius * u, b.p) - b.radius)) {
      q = a.p - a.radius * u;
    }
    const Site& ref = a.radius > b.radius ? a : b;
    return normalLine(q, materialNormal(ref, q));
  }
  const RadiusFunction rf{RadiusFunction::Of::Rho, -a.sigma * a.radius, static_cast<double>(a.sigma), 0.0};
  if (D <= tol) {
    // Concentric circles: a circle midway, when one is convex and the other concave.
    const double rho = -s * k / 2;
    if (s > 0 || rho <= tol) return out;
    out.curve.kind = MaCurve::Kind::Circle;
    out.curve.origin = a.p;
    out.curve.num = rho;
    out.curve.den0 = 1.0;
    out.curve.den1 = 0.0;
    out.r = rf;
    out.ok = true;
    return out;
  }
  if (std::abs(k) <= tol) {
    if (s < 0) return out;
    // Equal circles of the same concavity (two points included): the perpendicular bisector.
    out.curve.kind = MaCurve::Kind::Line;
    out.curve.origin = a.p + 0.5 * w;
    out.curve.direction = perpLeft(w / D);
    out.r = {RadiusFunction::Of::Hypot, -a.sigma * a.radius, static_cast<double>(a.sigma), D / 2};
    out.ok = true;
    return out;
  }
  const double num = D * D - k * k;
  if ((num > 0) != (s > 0)) return out;
  out.curve.kind = D < std::abs(k) ? MaCurve::Kind::Ellipse : MaCurve::Kind::Hyperbola;
  out.curve.origin = a.p;
  out.curve.num = num;
  out.curve.den0 = 2 * s * k;
  out.curve.den1 = 2 * D;
  out.curve.axis = std::atan2(w.y, w.x);
  out.r = rf;
  out.ok = true;
  return out;
}

Bisector lineLine(const Site& a, const Site& b) {
  Bisector out;
  const double c = dot(a.n, b.n), s = cross(a.n, b.n);
  out.curve.kind = MaCurve::Kind::Line;
  if (std::abs(s) <= 1e-12) {
    if (c > 0) return out;
    // Antiparallel lines: the mid-parallel, at constant r (a corridor).
    const double gap = dot(a.n, b.p - a.p);
    if (gap <= 0) return out;
    out.curve.origin = a.p + a.n * (gap / 2);
    out.curve.direction = {a.n.y, -a.n.x};
    out.r = {RadiusFunction::Of::T, gap / 2, 0.0, 0.0};
    out.ok = true;
    return out;
  }
  if (c < 0) {
    // Lines facing each other (the walls of a gap): where they are nearly parallel their intersection
    // lies far off (5e8 of a unit shape's diagonal beside the nearly exact grids of square holes), and
    // a parameter counted from there would round to 1e-7. The bisector (a.n - b.n)·x = a.n·a.p - b.n·b.p
    // is well conditioned: its point nearest the two lines' points is the origin, r linear from there.
    const Vec2 normal = a.n - b.n, m = 0.5 * (a.p + b.p);
    const double nn = dot(normal, normal);
    const Vec2 o = m - ((dot(normal, m) - (dot(a.n, a.p) - dot(b.n, b.p))) / nn) * normal;
    Vec2 d = perpLeft(normal) / std::sqrt(nn);
    if (dot(a.n, d) < 0) d = -d;
    out.curve.origin = o;
    out.curve.direction = d;
    out.r = {RadiusFunction::Of::T, a.dist(o), dot(a.n, d), 0.0};
    out.ok = true;
    return out;
  }
  // The intersection o of the lines (r = 0 there), then the direction along which both grow equally.
  const double ma = dot(a.n, a.p), mb = dot(b.n, b.p);
  const Vec2 o{(ma * b.n.y - mb * a.n.y) / s, (a.n.x * mb - b.n.x * ma) / s};
  Vec2 d = unit(perpLeft(a.n - b.n));
  if (dot(a.n, d) < 0) d = -d;
  out.curve.origin = o;
  out.curve.direction = d;
  out.r = {RadiusFunction::Of::T, 0.0, dot(a.n, d), 0.0};
  out.ok = true;
  return out;
}

// A linear equation a·(x, y, r) = b.
struct Lin {
  double a0, a1, a2, b;
};

Lin lineEquation(const Site& s, Vec2 o) { return {s.n.x, s.n.y, -1.0, dot(s.n, s.p - o)}; }

// Q_i - Q_j for circular sites relative to the origin o (see the file comment of sites.hpp).
Lin circleDifference(const Site& i, const Site& j, Vec2 o) {
  const Vec2 ci = i.p - o, cj = j.p - o;
  const double ki = dot(ci, ci) - i.radius * i.radius, kj = dot(cj, cj) - j.radius * j.radius;
  return {2 * (ci.x - cj.x), 2 * (ci.y - cj.y), 2 * (i.sigma * i.radius - j.sigma * j.radius), ki - kj};
}

// Roots of α s² + β s + γ = 0. The stable form (q = -(β ± √disc)/2, roots q/α and γ/q) stays accurate
// as α vanishes, the far root running off to infinity, which is dropped: no test of α against β or γ,
// which carry different units (lengths to different powers) and would depend on the shape's scale.
int quadraticRoots(double alpha, double beta, double gamma, double roots[2]) {
  if (alpha == 0) {
    if (beta == 0) return 0;
    roots[0] = -gamma / beta;
    return 1;
  }
  double disc = beta * beta - 4 * alpha * gamma;
  if (disc < 0) {
    // A tangency (double root) rounded below zero still counts.
    if (disc < -1e-12 * beta * beta - 1e-12 * std::abs(4 * alpha * gamma)) return 0;
    disc = 0;
  }
  const double q = -0.5 * (beta + std::copysign(std::sqrt(disc), beta));
  if (q == 0) {
    roots[0] = 0;
    return 1;
  }
  int n = 0;
  for (double root : {gamma / q, q / alpha}) {
    if (std::isfinite(root)) roots[n++] = root;
    if (disc == 0) break;
  }
  return n;
}

bool pointOnCurve(const Site& p, const Site& s, double tol) {
  return p.kind == Site::Kind::Point && s.kind != Site::Kind::Point && std::abs(s.dist(p.p)) <= tol;
}

// x = q + r d (the normal of a point site q lying on a curve), with a third site t: solve for r.
int onNormal(Vec2 q, Vec2 d, const Site& t, double roots[2]) {
  switch (t.kind) {
    case Site::Kind::Line: {
      // n·(q + r d - p) = r
      const double den = dot(t.n, d) - 1.0;
      if (std::abs(den) <= 1e-15) return 0;
      roots[0] = -dot(t.n, q - t.p) / den;
      return 1;
    }
    case Site::Kind::Point:
    case Site::Kind::Circle: {
      // |q + r d - c|² = (R + σ r)²
      const Vec2 e = q - t.p;
      return quadraticRoots(0.0, 2 * dot(e, d) - 2 * t.sigma * t.radius,
                            dot(e, e) - t.radius * t.radius, roots);
    }
  }
  return 0;
}

// Newton steps on dist_i(x) - r = 0 (i = 1..3) in (x, y, r): the closed forms lose digits to
// cancellation when the sites are far from the origin relative to their spacing.
void polish(const Site* s[3], Vec2& x0, double& r0) {
  // f gets dist_i - r at (x, r); the residual is the largest |f_i|.
  double f[3];
  auto residual = [&](Vec2 x, double r) {
    double most = 0.0;
    for (int i = 0; i < 3; ++i) {
      f[i] = s[i]->dist(x) - r;
      most = std::max(most, std::abs(f[i]));
    }
    return most;
  };
  Vec2 x = x0;
  double r = r0;
  double best = residual(x, r);
  // At rounding level no step helps any more.
  auto converged = [&] { return best <= 1e-15 * (std::abs(x.x) + std::abs(x.y) + std::abs(r)); };
  // The closed forms can be off by percents where the quadric cuts the line of the two planes at a
  // shallow angle; Newton converges from there in a few steps.
  for (int it = 0; it < 8 && !converged(); ++it) {
    Vec2 g[3];  // the gradients of the distances; the Jacobian's rows are (g_i, -1)
    for (int i = 0; i < 3; ++i) {
      g[i] = s[i]->n;
      if (s[i]->kind != Site::Kind::Line) {
        const double d = distance(x, s[i]->p);
        if (d == 0) return;
        g[i] = static_cast<double>(s[i]->sigma) * (x - s[i]->p) / d;
      }
    }
    // Rows 1 and 2 less row 0 leave (g_i - g_0)·dxy = f_i - f_0; row 0 then gives dr.
    const Vec2 u = g[1] - g[0], v = g[2] - g[0];
    const double det = cross(u, v);
    if (!(std::abs(det) > 1e-12)) break;
    const double b1 = f[1] - f[0], b2 = f[2] - f[0];
    const Vec2 dxy{(b1 * v.y - b2 * u.y) / det, (u.x * b2 - v.x * b1) / det};
    x -= dxy;
    r -= dot(g[0], dxy) - f[0];
    // Keep a step only where it helped (near a tangency Newton may wander off).
    const double res = residual(x, r);
    if (!isFinite(x) || !(res < best)) break;
    best = res;
    x0 = x;
    r0 = r;
  }
}

// Roots t of c.dist(o + t d) = r(t) along the line bisector `ab` (o, d unit) of two lines, two points or
// a point on a line, for a line or point c: linear or quadratic in t, as r is k + s t or, between two
// points, sqrt(base² + t²). Squaring keeps the roots where c's distance and r have the same sign.
// -1 where r has another form.
int alongLine(const Bisector& ab, const Site& c, double tol, double roots[2]) {
  const Vec2 o = ab.curve.origin, d = ab.curve.direction;
  const RadiusFunction& rf = ab.r;
  const double k = rf.constant, s = rf.slope;
  if (c.kind == Site::Kind::Line) {
    // n·(o - p) + t n·d = r(t)
    const double beta = dot(c.n, o - c.p), alpha = dot(c.n, d);
    if (rf.of == RadiusFunction::Of::T) {
      if (std::abs(alpha - s) <= 1e-14) return 0;
      roots[0] = (k - beta) / (alpha - s);
      return 1;
    }
    if (rf.of != RadiusFunction::Of::Hypot || k != 0 || s != 1) return -1;
    double t[2];
    const int n = quadraticRoots(alpha * alpha - 1, 2 * alpha * beta, beta * beta - rf.base * rf.base, t);
    int kept = 0;
    for (int i = 0; i < n; ++i) {
      if (beta + alpha * t[i] >= -tol) roots[kept++] = t[i];
    }
    return kept;
  }
  if (c.kind != Site::Kind::Point) return -1;
  // |e + t d|² = r(t)², e = o - q
  const Vec2 e = o - c.p;
  if (rf.of == RadiusFunction::Of::T) {
    return quadraticRoots(1 - s * s, 2 * (dot(e, d) - k * s), dot(e, e) - k * k, roots);
  }
  if (rf.of != RadiusFunction::Of::Hypot || k != 0 || s != 1) return -1;
  return quadraticRoots(0.0, 2 * dot(e, d), dot(e, e) - rf.base * rf.base, roots);
}

}  // namespace

Site Site::line(Vec2 a, Vec2 b) { return {Kind::Line, a, perpLeft(unit(b - a)), 0.0, 1}; }

Site siteOf(const MatElement& e) {
  switch (e.kind) {
    case MatElement::Kind::Line: return Site::line(e.start, e.end);
    case MatElement::Kind::Arc: return Site::circle(e.center, e.radius, e.ccw ? -1 : 1);
    case MatElement::Kind::ReflexVertex: return Site::point(e.center);
  }
  return {};
}

const Site& touchingSite(const Site& a, const Site& b) {
  // Curvature towards the material: a convex circle's 1/R > a line's 0 > a concave circle's -1/R > a point's.
  auto bend = [](const Site& s) {
    if (s.kind == Site::Kind::Line) return 0.0;
    return s.radius > 0 ? -s.sigma / s.radius : -std::numeric_limits<double>::infinity();
  };
  return bend(a) >= bend(b) ? a : b;
}

const Site& focusSite(const Site& a, const Site& b, double reach) {
  const bool convex_a = a.sigma < 0, convex_b = b.sigma < 0;
  if (convex_a) reach = std::min(reach, a.radius);
  if (convex_b) reach = std::min(reach, b.radius);
  auto farthest = [&](const Site& s, bool convex) { return convex ? s.radius : s.radius + reach; };
  const double fa = farthest(a, convex_a), fb = farthest(b, convex_b);
  if (fa != fb) return fa < fb ? a : b;
  return convex_b && !convex_a ? b : a;
}

Vec2 normalAt(const Site& s, Vec2 q) { return s.kind == Site::Kind::Line ? s.n : materialNormal(s, q); }

Bisector bisector(const Site& a, const Site& b, double tol) {
  if (a.kind == Site::Kind::Line && b.kind == Site::Kind::Line) return lineLine(a, b);
  if (a.kind == Site::Kind::Line) return circleLine(b, a, tol);
  if (b.kind == Site::Kind::Line) return circleLine(a, b, tol);
  return circleCircle(a, b, tol);
}

int equidistant(const Site& a, const Site& b, const Site& c, double tol, std::array<Equidistant, 4>& out,
                const Bisector* ab) {
  const Site* s[3] = {&a, &b, &c};
  int count = 0;
  auto accept = [&](Vec2 x, double r) {
    auto valid = [&] {
      if (!(r >= -tol) || !isFinite(x)) return false;
      for (const Site* t : s) {
        if (t->kind == Site::Kind::Circle && t->radius + t->sigma * r < -tol) return false;
      }
      return true;
    };
    if (!valid()) return;
    polish(s, x, r);
    if (!valid()) return;
    for (int i = 0; i < count; ++i) {
      if (distance(out[i].x, x) <= tol && std::abs(out[i].r - r) <= tol) return;
    }
    if (count < 4) out[count++] = {x, std::max(r, 0.0)};
  };

  // A point on another site's curve: the pair agrees only along the normal there.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i == j || !pointOnCurve(*s[i], *s[j], tol)) continue;
      const Vec2 q = s[i]->p;
      const Vec2 d = normalAt(*s[j], q);
      double roots[2];
      const int n = onNormal(q, d, *s[3 - i - j], roots);
      for (int k = 0; k < n; ++k) accept(q + roots[k] * d, roots[k]);
      return count;
    }
  }

  // Along a line bisector of a and b (no circles: their bisectors are conics but for equal radii),
  // one equation in its parameter; the points are those of the planes and quadric below. alongLine
  // declines a circle c.
  if (ab && ab->curve.kind == MaCurve::Kind::Line && a.kind != Site::Kind::Circle &&
      b.kind != Site::Kind::Circle) {
    double roots[2];
    const int n = alongLine(*ab, c, tol, roots);
    if (n >= 0) {
      for (int k = 0; k < n; ++k) accept(ab->curve.at(roots[k]), ab->r(ab->curve, roots[k]));
      return count;
    }
  }
  const Vec2 o = (a.p + b.p + c.p) / 3.0;
  Lin lin[3];
  int nlin = 0;
  const Site* quad = nullptr;
  for (const Site* t : s) {
    if (t->kind == Site::Kind::Line) {
      lin[nlin++] = lineEquation(*t, o);
    } else if (!quad) {
      quad = t;
    } else {
      lin[nlin++] = circleDifference(*quad, *t, o);
    }
  }
  if (!quad) {
    // Three lines: the in- or excentre with r measured on the material sides.
    const Lin &p = lin[0], &q = lin[1], &r = lin[2];
    const double det = p.a0 * (q.a1 * r.a2 - q.a2 * r.a1) - p.a1 * (q.a0 * r.a2 - q.a2 * r.a0) +
                       p.a2 * (q.a0 * r.a1 - q.a1 * r.a0);
    if (std::abs(det) <= 1e-14) return 0;
    const double dx = p.b * (q.a1 * r.a2 - q.a2 * r.a1) - p.a1 * (q.b * r.a2 - q.a2 * r.b) +
                      p.a2 * (q.b * r.a1 - q.a1 * r.b);
    const double dy = p.a0 * (q.b * r.a2 - q.a2 * r.b) - p.b * (q.a0 * r.a2 - q.a2 * r.a0) +
                      p.a2 * (q.a0 * r.b - q.b * r.a0);
    const double dr = p.a0 * (q.a1 * r.b - q.b * r.a1) - p.a1 * (q.a0 * r.b - q.b * r.a0) +
                      p.b * (q.a0 * r.a1 - q.a1 * r.a0);
    accept(o + Vec2{dx / det, dy / det}, dr / det);
    return count;
  }
  // Two planes in (x, y, r) meet in the line P + s Q; the quadric of `quad` cuts it.
  const Lin &p = lin[0], &q = lin[1];
  const double Q[3] = {p.a1 * q.a2 - p.a2 * q.a1, p.a2 * q.a0 - p.a0 * q.a2, p.a0 * q.a1 - p.a1 * q.a0};
  const double qq = Q[0] * Q[0] + Q[1] * Q[1] + Q[2] * Q[2];
  const double np = std::sqrt(p.a0 * p.a0 + p.a1 * p.a1 + p.a2 * p.a2);
  const double nq = std::sqrt(q.a0 * q.a0 + q.a1 * q.a1 + q.a2 * q.a2);
  if (qq <= 1e-24 * np * np * nq * nq) return 0;
  // P = (b_p (A_q × Q) + b_q (Q × A_p)) / |Q|²
  const double aqQ[3] = {q.a1 * Q[2] - q.a2 * Q[1], q.a2 * Q[0] - q.a0 * Q[2], q.a0 * Q[1] - q.a1 * Q[0]};
  const double Qap[3] = {Q[1] * p.a2 - Q[2] * p.a1, Q[2] * p.a0 - Q[0] * p.a2, Q[0] * p.a1 - Q[1] * p.a0};
  double P[3];
  for (int i = 0; i < 3; ++i) P[i] = (p.b * aqQ[i] + q.b * Qap[i]) / qq;
  const Vec2 e = Vec2{P[0], P[1]} - (quad->p - o);
  const Vec2 qxy{Q[0], Q[1]};
  const double base = quad->radius + quad->sigma * P[2];
  const double alpha = dot(qxy, qxy) - Q[2] * Q[2];
  const double beta = 2 * (dot(e, qxy) - quad->sigma * Q[2] * base);
  const double gamma = dot(e, e) - base * base;
  double roots[2];
  const int n = quadraticRoots(alpha, beta, gamma, roots);
  for (int k = 0; k < n; ++k) {
    accept(o + Vec2{P[0] + roots[k] * Q[0], P[1] + roots[k] * Q[1]}, P[2] + roots[k] * Q[2]);
  }
  return count;
}

}  // namespace matmesh::mat
