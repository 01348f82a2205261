// The medial axis transform (MAT) of a planar region bounded by lines and circular arcs: section 3 of
// Gursoy & Patrikalakis (1992), Algorithm 1. Its results, as plain data:
//
// - the boundary elements of the MAT (3.2): lines, arcs and reflex vertices, a reflex vertex being a
//   concave arc of radius zero, each referring back to the shape's loop and element;
// - the branch points (3.2, Fig. 3): initial (two nonadjacent offset elements become tangent; the radius
//   function has a local minimum), intermediate (offset elements shrink to a point; fronts merge), final
//   (an offset contour vanishes; a local maximum), and the convex vertices where branches end (3.3);
// - the MA branches S(e_i, e_j) (3.2): each the locus equidistant from two elements, an exact conic piece
//   (line, parabola, ellipse, hyperbola, circle) with its radius function r (3.1, eq. 2), and the
//   Voronoi edges that bound regions without being part of the MA (3.3: at reflex and flat vertices,
//   and at convex vertices whose material angle exceeds the threshold angle TA, 3.2);
// - the offset stages: the ordered effective offset distances H (eq. 8) with their branch points;
// - the Voronoi regions (3.3, 3.4), one face per boundary element, in a half-edge structure.
//
// Conventions (DESIGN.md): the shape is normalised (outer loop counter-clockwise, holes clockwise, the
// material on the left of every element); distances are absolute; `tolerance` fields are absolute
// lengths derived from the bounding-box diagonal.
#pragma once

#include <matmesh/shape.hpp>

#include <boost/container/small_vector.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace matmesh {

/// A short list of indices, the first four inline (a std::vector-like container).
using SmallInts = boost::container::small_vector<int, 4>;

/// Parameters of the MAT stage, with their defaults.
struct MatParams {
  /// Threshold angle TA in degrees (3.2): a convex vertex whose material angle is at most TA gets an MA
  /// branch; above it the bisector of its two elements is kept only as a Voronoi edge (an "artificial"
  /// branch of a curve approximated by lines). 170 means a circle drawn as a regular 36-gon (170°) still
  /// branches while a 64-gon (174.375°) has none; 180 gives the classical medial axis.
  double threshold_angle_deg = 170.0;
  /// Branch points closer than this (relative to the bounding-box diagonal) are one branch point; it is
  /// how simultaneous events (a square's four corners meeting at its centre) become one point of degree k.
  double merge_tolerance = 1e-9;
  bool operator==(const MatParams&) const = default;
};

/// A boundary element of the MAT (3.2): a line, a circular arc, or a reflex vertex of the boundary
/// (material angle above π), which offsets like a concave arc of radius 0 (`center` == `start` ==
/// `end`, `radius` 0). The material is on the left when walking from `start` to `end`.
struct MatElement {
  enum class Kind { Line, Arc, ReflexVertex };
  Kind kind = Kind::Line;
  int loop = 0;     // 0 the outer loop, k > 0 hole k (Shape::holes[k-1])
  int element = 0;  // index in that loop; a reflex vertex refers to the element that starts at it
  Vec2 start{0.0}, end{0.0};  // (glm leaves a vector uninitialised; equality compares every field)
  Vec2 center{0.0};           // arcs and reflex vertices
  double radius = 0.0;  // arcs
  bool ccw = true;      // arcs: counter-clockwise about `center`
  int prev = -1, next = -1;  // the neighbouring MAT elements along the loop

  /// Concave: the inward offset grows (reflex vertices, arcs turning clockwise with the material on the
  /// left, i.e. away from the centre); convex arcs shrink towards their centre (3.2).
  bool concave() const { return kind == Kind::ReflexVertex || (kind == Kind::Arc && !ccw); }
  bool operator==(const MatElement&) const = default;
};

/// Closest point of the closed arc element e to p.
Vec2 closestPointOnArc(const MatElement& e, Vec2 p);
/// Closest point of the closed element to p. Inline for lines and vertices: the medial axis and its
/// checks take millions.
inline Vec2 closestPoint(const MatElement& e, Vec2 p) {
  switch (e.kind) {
    case MatElement::Kind::Line: return closestOnSegment(p, e.start, e.end);
    case MatElement::Kind::ReflexVertex: return e.center;
    case MatElement::Kind::Arc: break;
  }
  return closestPointOnArc(e, p);
}
/// Distance from p to the closed element (a reflex vertex is a point).
inline double distanceTo(const MatElement& e, Vec2 p) { return distance(p, closestPoint(e, p)); }

/// An exact bisector curve, parametrised by t.
///  - Line: point(t) = origin + t·direction (unit direction).
///  - Conics (Parabola, Ellipse, Hyperbola, Circle) in polar form about the focus `origin`, t being the
///    polar angle: point(t) = origin + ρ(t)·(cos t, sin t), ρ(t) = num / (den0 + den1·cos(t − axis)).
///    The eccentricity is |den1 / den0| (0 for a circle, 1 for a parabola).
struct MaCurve {
  enum class Kind { Line, Parabola, Ellipse, Hyperbola, Circle };
  Kind kind = Kind::Line;
  Vec2 origin;
  Vec2 direction{1.0, 0.0};
  double num = 0.0, den0 = 1.0, den1 = 0.0, axis = 0.0;

  Vec2 at(double t) const;
  /// Distance from the focus (conics) or from `origin` (lines) at t.
  double rho(double t) const;
  /// The parameter of a point on (or, for a nearby point, next to) the curve.
  double param(Vec2 p) const;
  double eccentricity() const;
  bool operator==(const MaCurve&) const = default;
};

const char* kindName(MaCurve::Kind k);

/// The radius function r (3.1, eq. 2) along a branch: the distance to its two elements, exactly, as a
/// function of the curve parameter t.
///  - T:     r = constant + slope·t            (bisectors of two lines; normals at vertices)
///  - Rho:   r = constant + slope·ρ(t)         (conics: distance to the focus, shifted by an arc radius)
///  - Hypot: r = constant + slope·sqrt(base² + t²)   (two points or equal circles: t from their midpoint)
struct RadiusFunction {
  enum class Of { T, Rho, Hypot };
  Of of = Of::T;
  double constant = 0.0, slope = 1.0, base = 0.0;

  double operator()(const MaCurve& c, double t) const;
  bool operator==(const RadiusFunction&) const = default;
};

// Inline: evaluated millions of times along the branches being traced.
inline Vec2 MaCurve::at(double t) const {
  if (kind == Kind::Line) return origin + t * direction;
  return origin + rho(t) * Vec2{std::cos(t), std::sin(t)};
}

inline double RadiusFunction::operator()(const MaCurve& c, double t) const {
  switch (of) {
    case Of::T: return constant + slope * t;
    case Of::Rho: return constant + slope * c.rho(t);
    case Of::Hypot: return constant + slope * norm(Vec2{base, t});
  }
  return 0.0;
}

/// A branch point (3.2, Fig. 3) or, for the half-edge structure, a boundary vertex where only Voronoi
/// edges start.
struct BranchPoint {
  enum class Kind {
    Initial,        // r has a local minimum: two nonadjacent offset elements touch (a split or merge)
    Intermediate,   // fronts merge: the middle element of a triplet shrinks to a point
    Final,          // r has a local maximum: an offset contour vanishes
    ConvexVertex,   // a convex boundary vertex with material angle ≤ TA: an MA branch ends here (3.3)
    BoundaryVertex  // a reflex, flat or above-TA convex vertex: only Voronoi edges start here
  };
  Kind kind = Kind::Intermediate;
  Vec2 position;
  double h = 0.0;             // the radius function at the point = the offset distance of the event
  // Two to four of each at almost every point: kept inline, two allocations less per point (measured:
  // 5.0 M fewer instructions for the axis of the 10⁴ square plate, 0.8 % of the whole).
  SmallInts elements;  // MAT elements at distance h, ascending
  SmallInts branches;  // incident branches (MA branches and Voronoi edges), ascending
  bool operator==(const BranchPoint&) const = default;
};

const char* kindName(BranchPoint::Kind k);

/// An MA branch S(e_i, e_j) (3.2) between two branch points, or a Voronoi edge (3.3) when
/// `voronoi_edge` is set. The piece is curve.at(t) for t from t0 (at branch point `start`) to t1 (at
/// `end`), in either order of value; r(t) is its radius function. A branch with no end points (start ==
/// end == -1) is a closed curve: the circle midway between two concentric circles.
struct MaBranch {
  int element_a = -1, element_b = -1;  // the two MAT elements, element_a < element_b
  int start = -1, end = -1;            // branch points
  MaCurve curve;
  double t0 = 0.0, t1 = 0.0;
  RadiusFunction r;
  bool voronoi_edge = false;

  Vec2 at(double t) const { return curve.at(t); }
  double radius(double t) const { return r(curve, t); }
  /// Point and radius at s in [0, 1] from start to end.
  Vec2 pointAt(double s) const { return at(t0 + s * (t1 - t0)); }
  double radiusAt(double s) const { return radius(t0 + s * (t1 - t0)); }
  bool operator==(const MaBranch&) const = default;
};

/// An effective offset distance H (eq. 8) and the branch points at which the offset contour changes
/// topology there (initial, intermediate and final; several when events are simultaneous).
struct OffsetStage {
  double h = 0.0;
  std::vector<int> branch_points;
  bool operator==(const OffsetStage&) const = default;
};

/// A half-edge of the Voronoi decomposition: part of a region's boundary cycle, region on its left.
/// `kind` Element: the region's own boundary element (twin -1: the outside; a reflex vertex gives a
/// zero-length one); Branch: an MA branch or Voronoi edge, traversed from curve parameter t0 to t1
/// unless `reversed`, with its twin in the region across it.
struct HalfEdge {
  enum class Kind : unsigned char { Element, Branch };
  Kind kind = Kind::Branch;
  bool reversed = false;
  int index = -1;  // MAT element or branch
  int origin = -1, target = -1;  // branch points
  int region = -1, next = -1, prev = -1, twin = -1;
  bool operator==(const HalfEdge&) const = default;
};

/// The Voronoi region of one MAT element: the points whose nearest boundary point lies on it (3.1).
struct VoronoiRegion {
  int element = -1;
  int half_edge = -1;  // the region's Element half-edge; follow `next` around its boundary
  bool operator==(const VoronoiRegion&) const = default;
};

struct MedialAxis {
  std::vector<MatElement> elements;
  std::vector<BranchPoint> branch_points;
  std::vector<MaBranch> branches;
  std::vector<OffsetStage> stages;      // ascending h
  std::vector<VoronoiRegion> regions;   // regions[i].element == i
  std::vector<HalfEdge> half_edges;
  double tolerance = 0.0;  // absolute: merge_tolerance times the bounding-box diagonal
  std::string error;       // empty on success; otherwise what went wrong and where (the rest is empty)
  bool operator==(const MedialAxis&) const = default;
};

/// The MAT elements of a validated shape of lines and arcs (curves approximated before), as of its
/// normalised form (normalize: element indices are those of its loops): its lines and arcs in loop
/// order, each followed by a reflex vertex element where the loop turns into the material at the
/// element's end. O(n).
std::vector<MatElement> matElements(const Shape& shape);

/// The medial axis transform of a validated shape of lines and arcs (Algorithm 1), of the shape as
/// normalize orients it (element indices are those of its normalised loops). On an internal
/// inconsistency, the result carries `error` naming the place instead of a wrong axis. Expected
/// O(n log n) for n elements.
MedialAxis computeMedialAxis(const Shape& shape, const MatParams& params = {});

/// Invariants of a medial axis: index ranges, branch end points at the branch's ends with matching
/// radius, branch points equidistant from their elements, half-edge cycles (next/prev/twin consistent,
/// one Element half-edge per region), stages ascending. Returns the problems found ("" lines none).
std::vector<std::string> checkMedialAxis(const MedialAxis& axis);

/// One closed offset (grass-fire) contour at distance h (3.2): the points at distance h from the
/// boundary, as exact lines and arcs (the offsets of lines are lines; of arcs and reflex vertices,
/// arcs), oriented with the unburnt region (distance > h) on the left.
struct OffsetContour {
  Loop loop;
  std::vector<int> elements;  // elements[i]: the MAT element whose offset loop.elements[i] is
  bool operator==(const OffsetContour&) const = default;
};

/// The offset contours at distance h, 0 < h < the largest radius, cut from the Voronoi regions: in
/// region i the contour is the offset of element i at distance h. Empty for h at or beyond the
/// largest radius (everything burnt) and for an axis with an error.
std::vector<OffsetContour> offsetContours(const MedialAxis& axis, double h);

std::ostream& operator<<(std::ostream& os, const MatElement& e);
std::ostream& operator<<(std::ostream& os, const MaCurve& c);
std::ostream& operator<<(std::ostream& os, const BranchPoint& p);
std::ostream& operator<<(std::ostream& os, const MaBranch& b);
std::ostream& operator<<(std::ostream& os, const OffsetStage& s);
std::ostream& operator<<(std::ostream& os, const MedialAxis& m);

}  // namespace matmesh
