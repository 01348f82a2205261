// Whether any two of many segments meet, by a sweep line (Shamos–Hoey) with exact orientation tests,
// and, by the same sweep, how polygons that do not cross nest: O(n log n) however crowded the segments
// are. Private to the core.
#pragma once

#include <matmesh/geometry.hpp>

#include <utility>
#include <vector>

namespace matmesh {

/// True when two of the segments (none of zero length) meet anywhere but at an end point they share:
/// they cross, one touches another, or they overlap. Two segments that only share an end point do not
/// meet, whichever loops they are of.
bool segmentsMeet(const std::vector<std::pair<Vec2, Vec2>>& segments);

/// How closed polygons nest, by one sweep: parent[k] is the innermost polygon enclosing polygon k
/// (-1: none) and inside[i] the innermost one enclosing points[i] (-1: none; a point on a polygon
/// counts as on one side of it or the other). Polygons are given by their vertices in order (either
/// orientation), each vertex joined to the next and the last to the first. O(n log n) for n vertices
/// and points. False, and the two lists undefined, where two edges meet as in segmentsMeet: the
/// nesting of crossing polygons is not defined.
bool nestPolygons(const std::vector<std::vector<Vec2>>& polygons, const std::vector<Vec2>& points,
                  std::vector<int>& parent, std::vector<int>& inside);

}  // namespace matmesh
