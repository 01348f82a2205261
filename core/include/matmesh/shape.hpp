// The shape model: loops of boundary elements, one outer loop and any number of holes (paper 3.2).
//
// Orientation is normalised on construction by `normalize` (outer counter-clockwise, holes clockwise,
// so the material is always on the left when walking a loop); readers accept either orientation.
#pragma once

#include <matmesh/curves.hpp>

#include <string>
#include <vector>

namespace matmesh {

/// A closed chain of elements: each element's end point is the next one's start point.
struct Loop {
  std::vector<Element> elements;

  double signedArea() const;  // > 0 counter-clockwise; exact for lines and arcs
  Box boundingBox() const;
  double perimeter() const;
  Loop reversed() const;
  /// Largest gap |end(i) - start(i+1)| around the loop (0 for an exactly closed loop).
  double maxGap() const;
  bool operator==(const Loop&) const = default;
};

/// One connected planar region: an outer loop and the holes inside it.
struct Shape {
  Loop outer;
  std::vector<Loop> holes;

  double area() const;  // outer area minus hole areas
  Box boundingBox() const;
  double perimeter() const;
  /// Point-in-shape (inside the outer loop, outside every hole); points on the boundary count as inside.
  bool contains(Vec2 p) const;
  bool operator==(const Shape&) const = default;
};

/// Outer loop counter-clockwise, holes clockwise.
Shape normalize(Shape s);
/// Whether normalize reverses `loop` (an outer loop turning clockwise, a hole counter-clockwise), for
/// readers of a shape in its normalised orientation that do not copy it.
bool normalizeReverses(const Loop& loop, bool hole);

/// Joins two consecutive elements whose ends nearly coincide: moves the end of `prev` and the start of
/// `next` onto one point chosen so that arcs keep their end points on their circles (the medial axis
/// relies on it). The point is an arc's own end when the other element is a line or a curve, a curve's
/// end rather than a line's, the start of `next` for two lines; for two arcs, the intersection of their
/// circles when it lies within `reach` (the join tolerance) of both ends, else the middle of the two ends,
/// each arc then refitted through it with its centre moved along the new chord's bisector as little as
/// possible. `prev` and `next` may be the same element (a loop of one): it is closed on itself.
void joinEnds(Element& prev, Element& next, double reach);

/// Winding number of a closed loop about a point p not on it (exact for lines and arcs, curves are
/// sampled at 64 points per knot span).
int windingNumber(const Loop& loop, Vec2 p);

/// How nested loops of a drawing are sorted into regions and holes.
enum class FillRule { EvenOdd, NonZero };

/// Builds regions from unordered closed loops (SVG paths, DXF entities, Triangle's segments). EvenOdd:
/// a loop at even nesting depth is an outer loop, at odd depth a hole of its innermost enclosing outer
/// loop. NonZero: loops keep their drawn orientation, and a loop bounds filled material where the
/// winding number changes between 0 and nonzero across it. Regions come out in a stable order (by
/// their outer loop's bounding box: left to right, then bottom to top). Loops must not cross (validate first).
std::vector<Shape> assembleRegions(std::vector<Loop> loops, FillRule rule = FillRule::EvenOdd);

}  // namespace matmesh
