// Distance functions, exact bisectors and equidistant points of MAT elements (Gursoy & Patrikalakis
// 3.2: "the MA consists of straight line segments and arcs of conics"; branch points as intersections
// of branches, "line to line, line to conic, conic to conic"). Internal to the mat stage.
//
// Every element is reduced to a Site, the signed distance to its supporting curve, positive on the
// material side near the element: a point (reflex vertex, or an element's end point), a circle (an arc;
// `sigma` +1 when concave: the material lies outside the circle, -1 when convex) or a line. Where two
// sites' distances agree is a line or a conic with a focus at a point or circle centre; where three
// agree is found from two linear equations in (x, y, r) and one quadric (the Apollonius problem).
#pragma once

#include <matmesh/mat.hpp>

#include <array>

namespace matmesh::mat {

struct Site {
  enum class Kind { Point, Circle, Line };
  Kind kind = Kind::Point;
  Vec2 p;              // the point; the circle's centre; a point of the line
  Vec2 n;              // line: unit normal towards the material
  double radius = 0.0; // circle
  int sigma = 1;       // circle: +1 concave (distance |x-c| - R), -1 convex (R - |x-c|)

  static Site point(Vec2 p) { return {Kind::Point, p, {}, 0.0, 1}; }
  static Site circle(Vec2 c, double r, int sigma) { return {Kind::Circle, c, {}, r, sigma}; }
  /// The line through a and b with the material on the left of a→b.
  static Site line(Vec2 a, Vec2 b);

  bool circular() const { return kind != Kind::Line; }
  /// Point: |x - p|. Circle: sigma (|x - c| - R). Line: n·(x - p).
  double dist(Vec2 x) const {
    switch (kind) {
      case Kind::Point: return distance(x, p);
      case Kind::Circle: return sigma * (distance(x, p) - radius);
      case Kind::Line: return dot(n, x - p);
    }
    return 0.0;
  }
};

/// The supporting site of a MAT element (a line, an arc's circle, a reflex vertex's point).
Site siteOf(const MatElement& e);

/// The bisector of two sites: where a.dist == b.dist, with the radius function giving that common
/// distance. Lines: the angle bisector (parameter increasing into the material, r = 0 at the
/// intersection), the mid-parallel of antiparallel lines (r constant), the perpendicular bisector of
/// two points. A point on the other site's curve (an element's own end point, a G1 joint) gives the
/// normal there, r = t. Conics: polar about a's focus, or b's when only b is circular.
/// `ok` is false when the two distances never agree (parallel lines facing the same way, and the like).
struct Bisector {
  MaCurve curve;
  RadiusFunction r;
  bool ok = false;
};
Bisector bisector(const Site& a, const Site& b, double tol);

/// Of two sites whose curves touch or nearly touch at a point (a joint of two elements): the one
/// along whose normal there the two distances keep agreeing as far as their branch can run, to about
/// the turn squared times that length: the one bending more towards the material (a convex arc
/// before a line, a line before a concave arc, the smaller of two convex arcs, the larger of two
/// concave ones). The other normal strays by the turn times the length, and the line of centres of
/// two nearly tangent circles passes about √(gap·R) off the joint.
const Site& touchingSite(const Site& a, const Site& b);

/// Of two circular sites, the one whose centre the conic between them is written about (bisector(focus,
/// other)): the one nearer the branch at worst, as polar coordinates about a focus at distance ρ round a
/// conic's computed distance by about ρ² / (its gap) ulps. A point on the branch lies ρ = R - r from a
/// convex circle's centre and R + r from a concave one's (a point: R = 0), r at most `reach` (the
/// largest radius the shape allows) and, beside a convex circle, at most its radius. So a point or a
/// small hole, never the far centre of a nearly straight arc; of circles alike in size the convex one,
/// about whose centre its branch ends (see touchingSite), the smaller of two convex or two concave.
const Site& focusSite(const Site& a, const Site& b, double reach);

/// The unit normal into the material at a point q of a site's curve (a line's normal anywhere).
Vec2 normalAt(const Site& s, Vec2 q);

/// A point where three site distances agree, and the common distance r.
struct Equidistant {
  Vec2 x;
  double r = 0.0;
};

/// All points with a.dist == b.dist == c.dist == r >= -tol (and |x - centre| >= -tol for circles);
/// none when the three curves have no such point, or infinitely many (rank-deficient). `tol` is an
/// absolute length. Where a point site lies on a line or circle site (an element's end point), the
/// pair's equidistant set is the normal there, and the solver uses that normal instead of the
/// singular quadric. `ab`, when given, is the bisector of a and b (as `bisector` gives it, or the angle
/// bisector from their common vertex); where it is a line and no site a circle, the points are found
/// along it, a linear or quadratic equation in its parameter (measured on the 10⁴ square plate: the
/// solver's instructions 95.6 M -> 85.1 M).
int equidistant(const Site& a, const Site& b, const Site& c, double tol, std::array<Equidistant, 4>& out,
                const Bisector* ab = nullptr);

}  // namespace matmesh::mat
