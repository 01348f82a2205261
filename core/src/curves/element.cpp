// Operations on any boundary element (curves.hpp): end points, evaluation, length, area, distance.
#include <matmesh/curves.hpp>

#include <array>

namespace matmesh {
namespace {

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

// 16-point Gauss-Legendre nodes and weights on [-1, 1], computed once by Newton's method.
struct GaussLegendre {
  std::array<double, 16> x, w;
  GaussLegendre() {
    const int n = 16;
    for (int i = 0; i < n; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = 0;
        for (int j = 1; j <= n; ++j) {
          const double p2 = p1;
          p1 = p0;
          p0 = ((2 * j - 1) * z * p1 - (j - 1) * p2) / j;
        }
        dp = n * (z * p0 - p1) / (z * z - 1);
        const double dz = p0 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2 / ((1 - z * z) * dp * dp);
    }
  }
};
const GaussLegendre& gauss() {
  static const GaussLegendre g;
  return g;
}

// ∫ f over each knot span of a curve, split into `sub` pieces, with 16-point Gauss-Legendre.
template <class F> double integrateCurve(const Nurbs& c, int sub, F f) {
  const auto& g = gauss();
  const auto breaks = c.spanBreaks();
  double sum = 0;
  for (size_t s = 0; s + 1 < breaks.size(); ++s) {
    for (int k = 0; k < sub; ++k) {
      const double a = breaks[s] + (breaks[s + 1] - breaks[s]) * k / sub;
      const double b = breaks[s] + (breaks[s + 1] - breaks[s]) * (k + 1) / sub;
      const double h = 0.5 * (b - a), m = 0.5 * (a + b);
      for (int i = 0; i < 16; ++i) sum += g.w[i] * h * f(m + h * g.x[i]);
    }
  }
  return sum;
}

double curveParam(const Nurbs& c, double t) { return c.t0() + t * (c.t1() - c.t0()); }

}  // namespace

const char* kindName(ElementKind k) {
  switch (k) {
    case ElementKind::Line: return "line";
    case ElementKind::Arc: return "arc";
    case ElementKind::Curve: return "curve";
  }
  return "?";
}

Vec2 startPoint(const Element& e) {
  return std::visit(Overloaded{[](const Line& l) { return l.a; }, [](const Arc& a) { return a.start; },
                               [](const Nurbs& c) { return c.at(c.t0()); }},
                    e);
}

Vec2 endPoint(const Element& e) {
  return std::visit(Overloaded{[](const Line& l) { return l.b; }, [](const Arc& a) { return a.end; },
                               [](const Nurbs& c) { return c.at(c.t1()); }},
                    e);
}

Vec2 pointAt(const Element& e, double t) {
  return std::visit(Overloaded{[t](const Line& l) { return t <= 0 ? l.a : t >= 1 ? l.b : l.a + t * (l.b - l.a); },
                               [t](const Arc& a) { return a.at(t); },
                               [t](const Nurbs& c) { return c.at(curveParam(c, t)); }},
                    e);
}

Vec2 tangentAt(const Element& e, double t) {
  const Vec2 d = std::visit(
      Overloaded{[](const Line& l) { return l.b - l.a; },
                 [t](const Arc& a) {
                   const Vec2 r = a.at(t) - a.center;
                   return a.ccw ? perpLeft(r) : -perpLeft(r);
                 },
                 [t](const Nurbs& c) {
                   Vec2 d = c.derivative(curveParam(c, t), t >= 1.0);
                   if (norm(d) == 0.0) {  // a degenerate end: step inside for the direction
                     const double u = t >= 1.0 ? 1.0 - 1e-7 : t + 1e-7;
                     d = t >= 1.0 ? pointAt(c, 1.0) - pointAt(c, u) : pointAt(c, u) - pointAt(c, t);
                   }
                   return d;
                 }},
      e);
  const double n = norm(d);
  return n > 0 ? d / n : d;
}

Element reversed(const Element& e) {
  return std::visit(Overloaded{[](const Line& l) -> Element { return Line{l.b, l.a}; },
                               [](const Arc& a) -> Element {
                                 Arc r = a;
                                 std::swap(r.start, r.end);
                                 r.ccw = !a.ccw;
                                 return r;
                               },
                               [](const Nurbs& c) -> Element {
                                 Nurbs r = c;
                                 std::reverse(r.points.begin(), r.points.end());
                                 std::reverse(r.weights.begin(), r.weights.end());
                                 // Mirrored about the domain's middle, so the domain stays [t0, t1].
                                 const double s = c.t0() + c.t1();
                                 for (size_t i = 0; i < c.knots.size(); ++i) r.knots[i] = s - c.knots[c.knots.size() - 1 - i];
                                 return r;
                               }},
                    e);
}

Box boundingBox(const Element& e) {
  Box b;
  std::visit(Overloaded{[&](const Line& l) { b.add(l.a), b.add(l.b); },
                        [&](const Arc& a) {
                          b.add(a.start), b.add(a.end);
                          const double a0 = a.startAngle(), sw = a.sweep();
                          for (int k = 0; k < 4; ++k) {  // the axis extremes the arc passes through
                            const double q = k * kPi / 2;
                            double d = a.ccw ? normalizeAngle(q - a0) : normalizeAngle(a0 - q);
                            if (d <= std::abs(sw)) b.add(a.center + a.radius * Vec2{std::cos(q), std::sin(q)});
                          }
                        },
                        [&](const Nurbs& c) {
                          for (Vec2 p : c.points) b.add(p);
                        }},
             e);
  return b;
}

double length(const Element& e) {
  return std::visit(Overloaded{[](const Line& l) { return distance(l.a, l.b); },
                               [](const Arc& a) { return a.radius * std::abs(a.sweep()); },
                               [](const Nurbs& c) {
                                 return integrateCurve(c, 8, [&](double t) { return norm(c.derivative(t)); });
                               }},
                    e);
}

double areaContribution(const Element& e, Vec2 origin) {
  return std::visit(Overloaded{[&](const Line& l) { return 0.5 * cross(l.a - origin, l.b - origin); },
                               [&](const Arc& a) {
                                 // Chord triangle from the origin plus the circular segment's signed area.
                                 const double s = a.sweep();
                                 const double segment = 0.5 * a.radius * a.radius * (s - std::sin(s));
                                 return 0.5 * cross(a.start - origin, a.end - origin) + segment;
                               },
                               [&](const Nurbs& c) {
                                 // Polynomial spans are integrated exactly; rational ones need more nodes.
                                 const bool rational = std::any_of(c.weights.begin(), c.weights.end(),
                                                                   [&](double w) { return w != c.weights[0]; });
                                 const Vec2 o = c.at(c.t0());
                                 const double inner = integrateCurve(c, rational ? 8 : 1, [&](double t) {
                                   return 0.5 * cross(c.at(t) - o, c.derivative(t));
                                 });
                                 return inner + 0.5 * cross(o - origin, c.at(c.t1()) - o);
                               }},
                    e);
}

double distanceTo(const Element& e, Vec2 p) {
  return std::visit(Overloaded{[p](const Line& l) { return distanceToSegment(p, l.a, l.b); },
                               [p](const Arc& a) {
                                 const Vec2 d = p - a.center;
                                 const double ang = std::atan2(d.y, d.x);
                                 const double a0 = a.startAngle(), sw = a.sweep();
                                 const double off = a.ccw ? normalizeAngle(ang - a0) : normalizeAngle(a0 - ang);
                                 if (off <= std::abs(sw)) return std::abs(norm(d) - a.radius);
                                 return std::min(distance(p, a.start), distance(p, a.end));
                               },
                               [p](const Nurbs& c) {
                                 // Dense samples, then golden-section refinement around every local
                                 // minimum: near a self-crossing or a tight bend the nearest sample can
                                 // lie on another branch than the nearest point.
                                 const auto br = c.spanBreaks();
                                 const int per = 64;
                                 std::vector<double> ts, ds;
                                 for (size_t s = 0; s + 1 < br.size(); ++s)
                                   for (int k = 0; k <= per; ++k) {
                                     ts.push_back(br[s] + (br[s + 1] - br[s]) * k / per);
                                     ds.push_back(distance(p, c.at(ts.back())));
                                   }
                                 double best = *std::min_element(ds.begin(), ds.end());
                                 const double g = 0.6180339887498949;
                                 for (size_t i = 0; i < ds.size(); ++i) {
                                   if ((i > 0 && ds[i - 1] < ds[i]) || (i + 1 < ds.size() && ds[i + 1] < ds[i])) continue;
                                   double lo = ts[i > 0 ? i - 1 : i], hi = ts[i + 1 < ts.size() ? i + 1 : i];
                                   for (int it = 0; it < 80 && hi > lo; ++it) {
                                     const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
                                     if (distance(p, c.at(m1)) < distance(p, c.at(m2))) hi = m2; else lo = m1;
                                   }
                                   best = std::min(best, distance(p, c.at(0.5 * (lo + hi))));
                                 }
                                 return best;
                               }},
                    e);
}

Element transformed(const Element& e, double m00, double m01, double m10, double m11, Vec2 t) {
  auto map = [&](Vec2 p) { return Vec2{m00 * p.x + m01 * p.y + t.x, m10 * p.x + m11 * p.y + t.y}; };
  // A similarity has orthogonal columns of equal length; tested on the matrix scaled by its first
  // column's length, so that tiny or huge scales neither underflow nor overflow.
  const double scale = std::hypot(m00, m10);
  const double n00 = m00 / scale, n10 = m10 / scale, n01 = m01 / scale, n11 = m11 / scale;
  const double det = n00 * n11 - n01 * n10;
  const double c1 = n01 * n01 + n11 * n11, c01 = n00 * n01 + n10 * n11;
  const bool similarity = scale > 0 && std::abs(1 - c1) <= 2e-12 && std::abs(c01) <= 1e-12;
  return std::visit(Overloaded{[&](const Line& l) -> Element { return Line{map(l.a), map(l.b)}; },
                               [&](const Arc& a) -> Element {
                                 if (!similarity) return transformed(arcToNurbs(a), m00, m01, m10, m11, t);
                                 Arc r = a;
                                 r.center = map(a.center);
                                 r.start = map(a.start);
                                 r.end = a.isFullCircle() ? r.start : map(a.end);
                                 r.radius = a.radius * scale;
                                 r.ccw = det > 0 ? a.ccw : !a.ccw;
                                 return r;
                               },
                               [&](const Nurbs& c) -> Element {
                                 Nurbs r = c;
                                 for (Vec2& p : r.points) p = map(p);
                                 return r;
                               }},
                    e);
}

}  // namespace matmesh

namespace matmesh {

namespace {

void moveEnd(Element& e, Vec2 p, bool at_start) {
  if (auto* l = std::get_if<Line>(&e)) {
    (at_start ? l->a : l->b) = p;
  } else if (auto* a = std::get_if<Arc>(&e)) {
    const bool full = a->isFullCircle();
    (at_start ? a->start : a->end) = p;
    if (full) a->start = a->end = p;
  } else {
    auto& c = std::get<Nurbs>(e);
    if (!c.isClamped()) c = c.clamped();
    (at_start ? c.points.front() : c.points.back()) = p;
  }
}

}  // namespace

void setStartPoint(Element& e, Vec2 p) { moveEnd(e, p, true); }
void setEndPoint(Element& e, Vec2 p) { moveEnd(e, p, false); }

}  // namespace matmesh
