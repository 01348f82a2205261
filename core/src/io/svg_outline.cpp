// SVG drawing commands to boundary elements (svg_internal.hpp): lines, quadratic and cubic Beziers,
// and elliptical arcs by the endpoint-to-centre conversion of SVG 1.1 appendix F.6.5 with the
// out-of-range radius correction of F.6.6. An arc that the current map makes circular becomes an exact
// Arc, any other an exact rational quadratic curve (ellipticalArc). Every element starts exactly at the
// previous one's end point, so a subpath's elements chain without gaps.
#include "svg_internal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace matmesh::io::svg {
namespace {

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

bool finiteElement(const Element& e) {
  return std::visit(Overloaded{[](const Line& l) { return isFinite(l.a) && isFinite(l.b); },
                               [](const Arc& a) {
                                 return isFinite(a.center) && std::isfinite(a.radius) && isFinite(a.start) &&
                                        isFinite(a.end);
                               },
                               [](const Nurbs& c) {
                                 return std::all_of(c.points.begin(), c.points.end(), isFinite);
                               }},
                    e);
}

// Same criterion as transformed(): orthogonal conjugate semi-axes of equal length make a circle. Scaled
// first, so that squares of tiny axes cannot underflow into a false match.
bool circular(Vec2 u, Vec2 v) {
  const double s = std::max({std::abs(u.x), std::abs(u.y), std::abs(v.x), std::abs(v.y)});
  if (s == 0) return false;
  u /= s, v /= s;
  const double uu = dot(u, u), vv = dot(v, v), uv = dot(u, v);
  return std::abs(uu - vv) <= 1e-12 * (uu + vv) && std::abs(uv) <= 1e-12 * (uu + vv);
}

}  // namespace

bool Affine::finite() const {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d) && std::isfinite(e) &&
         std::isfinite(f);
}

double Affine::normalizedDet() const {
  const double s = std::max({std::abs(a), std::abs(b), std::abs(c), std::abs(d)});
  return s == 0 ? 0.0 : (a / s) * (d / s) - (b / s) * (c / s);
}

Affine Affine::operator*(const Affine& r) const {
  return {a * r.a + c * r.b, b * r.a + d * r.b, a * r.c + c * r.d,
          b * r.c + d * r.d, a * r.e + c * r.f + e, b * r.e + d * r.f + f};
}

Vec2 OutlineBuilder::mapped(Vec2 p) const {
  const Vec2 q = map_.apply(p);
  if (!isFinite(q)) throw SyntaxError{"coordinates too large to represent", column_};
  return q;
}

void OutlineBuilder::beginIfNeeded() {
  // A drawing command right after Z starts a new subpath at the closed one's start (SVG 1.1, 8.3.3).
  if (open_) return;
  out_.push_back(Subpath{{}, false, column_});
  open_ = true;
}

void OutlineBuilder::emit(Element e, Vec2 end_user, Vec2 end_mapped) {
  if (!finiteElement(e)) throw SyntaxError{"coordinates too large to represent", column_};
  out_.back().elements.push_back(std::move(e));
  cur_ = end_user;
  cur_mapped_ = end_mapped;
}

void OutlineBuilder::moveTo(Vec2 p) {
  start_ = cur_ = p;
  start_mapped_ = cur_mapped_ = mapped(p);
  out_.push_back(Subpath{{}, false, column_});
  open_ = true;
}

void OutlineBuilder::lineTo(Vec2 p) {
  beginIfNeeded();
  if (p == cur_) return;  // no geometry; dropping it here spares the caller a zero-length warning
  const Vec2 q = mapped(p);
  emit(Line{cur_mapped_, q}, p, q);
}

void OutlineBuilder::quadTo(Vec2 c, Vec2 p) {
  beginIfNeeded();
  if (p == cur_ && c == cur_) return;
  const Vec2 q = mapped(p);
  emit(Nurbs::bezier({cur_mapped_, mapped(c), q}), p, q);
}

void OutlineBuilder::cubicTo(Vec2 c1, Vec2 c2, Vec2 p) {
  beginIfNeeded();
  if (p == cur_ && c1 == cur_ && c2 == cur_) return;
  const Vec2 q = mapped(p);
  emit(Nurbs::bezier({cur_mapped_, mapped(c1), mapped(c2), q}), p, q);
}

void OutlineBuilder::arcTo(double rx, double ry, double rotation_deg, bool large_arc, bool sweep, Vec2 p) {
  beginIfNeeded();
  if (p == cur_) return;  // F.6.2: identical end points omit the arc
  rx = std::abs(rx), ry = std::abs(ry);
  if (rx == 0 || ry == 0) return lineTo(p);  // F.6.2: a zero radius makes a line
  const double phi = std::fmod(rotation_deg, 360.0) * kPi / 180.0;
  const double cs = std::cos(phi), sn = std::sin(phi);
  // F.6.5 step 1 in the ellipse's unit-circle frame (coordinates divided by the radii): every quantity
  // stays bounded whatever the radii, where the textbook formula squares them.
  const Vec2 h = 0.5 * (cur_ - p);
  Vec2 q{(cs * h.x + sn * h.y) / rx, (-sn * h.x + cs * h.y) / ry};
  double lambda = dot(q, q);
  // Radii so extreme that the chord is lost against them: nothing but a line is representable.
  if (!(lambda > 0) || !std::isfinite(lambda)) return lineTo(p);
  if (lambda > 1) {  // F.6.6: radii too small are scaled up until the ellipse just reaches both ends
    const double s = std::sqrt(lambda);
    rx *= s, ry *= s, q /= s;
    lambda = 1;
  }
  // F.6.5 step 2. Near λ = 1 the square root turns rounding noise into a centre offset of ~1e-8·r;
  // a half ellipse (the usual way to write a circle in path data) gets its exact centre instead.
  const double radicand =
      1 - lambda <= 8 * std::numeric_limits<double>::epsilon() ? 0.0 : (1 - lambda) / lambda;
  const double k = (large_arc != sweep ? 1.0 : -1.0) * std::sqrt(radicand);
  const Vec2 cq{k * q.y, -k * q.x};
  // F.6.5 step 4: start angle and signed sweep, the sign chosen by the sweep flag.
  const Vec2 from = q - cq, to = -q - cq;
  const double a0 = std::atan2(from.y, from.x);
  double delta = std::atan2(cross(from, to), dot(from, to));
  if (!sweep && delta > 0) delta -= 2 * kPi;
  if (sweep && delta < 0) delta += 2 * kPi;
  // A sweep this small is a huge radius over a tiny chord: it deviates from the chord by under
  // |delta|/8 of its length, and an Arc with so remote a centre would lose more than that to rounding.
  if (std::abs(delta) < 1e-9) return lineTo(p);

  const Vec2 u = rx * Vec2{cs, sn}, v = ry * Vec2{-sn, cs};
  const Vec2 c = 0.5 * (cur_ + p) + cq.x * u + cq.y * v;  // step 3: the centre in user coordinates
  const Vec2 cm = mapped(c), um = map_.applyLinear(u), vm = map_.applyLinear(v), pm = mapped(p);
  if (circular(um, vm)) {
    Arc a;
    a.center = cm;
    a.radius = distance(cm, cur_mapped_);
    a.start = cur_mapped_;
    a.end = pm;
    a.ccw = (delta > 0) == (map_.normalizedDet() > 0);  // θ increases from u towards v; a mirror reverses that
    return emit(a, p, pm);
  }
  Nurbs n = ellipticalArc(cm, um, vm, a0, delta);
  n.points.front() = cur_mapped_;
  n.points.back() = pm;
  emit(std::move(n), p, pm);
}

void OutlineBuilder::close() {
  if (!open_) return;
  out_.back().closed = true;
  open_ = false;
  cur_ = start_;
  cur_mapped_ = start_mapped_;
}

void OutlineBuilder::ellipse(Vec2 c, double rx, double ry) {
  open_ = false;
  out_.push_back(Subpath{{}, true, column_});
  // θ runs from +x towards +y in user coordinates, the direction SVG draws circles and ellipses in
  // (SVG 1.1, 9.3 and 9.4), which matters under the nonzero rule.
  const Element local =
      rx == ry ? Element{Arc::circle(c, rx)} : Element{ellipticalArc(c, {rx, 0}, {0, ry}, 0, 2 * kPi)};
  const Element e = transformed(local, map_.a, map_.c, map_.b, map_.d, {map_.e, map_.f});
  emit(e, c + Vec2{rx, 0}, endPoint(e));
}

}  // namespace matmesh::io::svg
