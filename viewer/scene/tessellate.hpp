// Boundary elements as polylines for display. The viewer has no geometry of its own: it samples the
// core's `pointAt` densely enough that the polyline stays within a tolerance of the element, chosen as
// a fraction of a pixel so curves look exact at the current zoom.
#pragma once

#include <matmesh/curves.hpp>
#include <vector>

namespace matmesh::viewer {

/// Most points one element gets (a full circle at 1e6 zoom stays bounded).
constexpr int kMaxTessellationPoints = 8192;

/// Appends the element's points from its start to its end to `out`, within `tolerance` (absolute,
/// world units, > 0) of the element. The start point is skipped when it equals `out.back()`, so the
/// elements of a loop chain into one polyline. Lines give their end points; arcs evenly spaced points
/// (the sagitta of each chord below the tolerance); curves adaptive bisection per knot span, which
/// checks the quarter points too so an S-shaped span is not mistaken for a straight one.
void appendTessellation(std::vector<Vec2>& out, const Element& e, double tolerance);

/// The element alone as a polyline (appendTessellation into an empty vector).
std::vector<Vec2> tessellate(const Element& e, double tolerance);

}  // namespace matmesh::viewer
