// Boundary elements: straight lines, exact circular arcs and free-form curves (NURBS, which include
// quadratic and cubic Beziers). Section 3.2 of Gursoy & Patrikalakis: the MAT works on lines, arcs and
// reflex vertices; free-form curves are kept as curves and approximated by lines and arcs (biarcs,
// the paper's reference [38]) within a tolerance before the MAT (see approximate.hpp).
#pragma once

#include <matmesh/geometry.hpp>

#include <string>
#include <variant>
#include <vector>

namespace matmesh {

/// Straight segment from `a` to `b`.
struct Line {
  Vec2 a, b;
  bool operator==(const Line&) const = default;
};

/// Circular arc from `start` to `end` about `center`, counter-clockwise when `ccw`. The end points are
/// stored exactly (so loops close exactly); `radius` is |start - center|. `start == end` means the full
/// circle. Build arcs with the factories below rather than by hand.
struct Arc {
  Vec2 center;
  double radius = 0.0;
  Vec2 start, end;
  bool ccw = true;

  /// Arc of the circle (center, radius) from angle a0 sweeping by `sweep` radians (sign = sense).
  /// |sweep| >= 2π gives the full circle starting at a0.
  static Arc fromAngles(Vec2 center, double radius, double a0, double sweep);
  /// Full circle, counter-clockwise when `ccw`, starting at angle 0.
  static Arc circle(Vec2 center, double radius, bool ccw = true);
  /// Arc from p0 to p1 with DXF bulge b = tan(sweep/4) (b > 0: counter-clockwise). b must be nonzero.
  static Arc fromBulge(Vec2 p0, Vec2 p1, double bulge);
  /// Arc from p0 to p1 leaving p0 in direction t0 (need not be unit). Collinear t0 is a caller error.
  static Arc fromTangent(Vec2 p0, Vec2 t0, Vec2 p1);

  bool isFullCircle() const { return start == end; }
  double startAngle() const;
  /// Signed swept angle in radians: positive counter-clockwise, in (-2π, 2π], ±2π for a full circle.
  double sweep() const;
  /// Point at angle offset t·sweep from the start, t in [0, 1].
  Vec2 at(double t) const;
  bool operator==(const Arc&) const = default;
};

/// Rational B-spline curve (NURBS) of `degree` with `points.size()` control points, one weight each
/// (all 1 for a polynomial spline), and `points.size() + degree + 1` knots. The curve is the knot
/// domain's range [knots[degree], knots[points.size()]]; Beziers are the clamped single-span case.
struct Nurbs {
  int degree = 3;
  std::vector<Vec2> points;
  std::vector<double> weights;
  std::vector<double> knots;

  static Nurbs bezier(std::vector<Vec2> control_points);
  double t0() const { return knots[degree]; }
  double t1() const { return knots[points.size()]; }
  /// Point at parameter t in [t0(), t1()] (de Boor on homogeneous points).
  Vec2 at(double t) const;
  /// First derivative at t (from the left at interior knots when `from_left`).
  Vec2 derivative(double t, bool from_left = false) const;
  /// Distinct knot values inside the domain, t0() and t1() included: the curve is smooth between them.
  std::vector<double> spanBreaks() const;
  /// Checks sizes, monotone knots, positive finite weights, finite points; returns "" or what is wrong.
  std::string check() const;
  /// True when the end knots have full multiplicity, so the end points are the end control points.
  bool isClamped() const;
  /// The same curve with clamped ends (Boehm knot insertion): its first and last control points are then
  /// its end points. Requires check() to pass.
  Nurbs clamped() const;
  bool operator==(const Nurbs&) const = default;
};

using Element = std::variant<Line, Arc, Nurbs>;

enum class ElementKind { Line, Arc, Curve };
inline ElementKind kindOf(const Element& e) { return static_cast<ElementKind>(e.index()); }
const char* kindName(ElementKind k);

Vec2 startPoint(const Element& e);
Vec2 endPoint(const Element& e);
/// Point at normalised parameter t in [0, 1] (arc angle, curve parameter mapped linearly).
Vec2 pointAt(const Element& e, double t);
/// Unit tangent at normalised parameter t in the element's direction.
Vec2 tangentAt(const Element& e, double t);
/// The same point set traversed the other way.
Element reversed(const Element& e);
/// Tight bounding box for lines and arcs; the control polygon's box for curves (contains the curve).
Box boundingBox(const Element& e);
/// Arc length (numerical for curves, relative error below 1e-12 for smooth curves).
double length(const Element& e);
/// ∮ ((x-o) dy - (y-o) dx) / 2 along the element about the origin o: summed over a closed loop this is
/// its signed area, for any o; an o near the loop keeps precision for shapes far from (0, 0). Exact for
/// lines and arcs, Gauss-Legendre per knot span for curves (exact for polynomial curves of degree <= 15).
double areaContribution(const Element& e, Vec2 origin = {0.0, 0.0});
/// Moves the element's start (end) point to p, keeping the rest: a line's end, an arc's end point (a full
/// circle stays full), a curve's end control point (clamping the curve first when it is not clamped).
/// For snapping end points that already nearly coincide.
void setStartPoint(Element& e, Vec2 p);
void setEndPoint(Element& e, Vec2 p);
/// Unsigned distance from p to the element (curves: sampling and Newton refinement).
double distanceTo(const Element& e, Vec2 p);
/// Applies an affine map x -> M x + t with M = [[m00, m01], [m10, m11]]. Arcs stay arcs under
/// similarities (a mirror flips their sense) and become exact rational curves under any other map.
Element transformed(const Element& e, double m00, double m01, double m10, double m11, Vec2 t);
/// Exact rational quadratic NURBS of an arc (used for non-similar transforms, e.g. SVG skew).
Nurbs arcToNurbs(const Arc& a);
/// Exact rational quadratic NURBS of the elliptical arc c + cos(θ)·u + sin(θ)·v for θ from a0 sweeping
/// by `sweep` (signed radians; |sweep| >= 2π is the whole ellipse). u and v are the conjugate semi-axes.
Nurbs ellipticalArc(Vec2 c, Vec2 u, Vec2 v, double a0, double sweep);

}  // namespace matmesh
