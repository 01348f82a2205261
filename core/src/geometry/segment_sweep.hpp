// Whether any two of many segments meet, by a sweep line (Shamos–Hoey) with exact orientation tests:
// O(n log n) however crowded the segments are. Private to the core.
#pragma once

#include <matmesh/geometry.hpp>

#include <utility>
#include <vector>

namespace matmesh {

/// True when two of the segments (none of zero length) meet anywhere but at an end point they share:
/// they cross, one touches another, or they overlap. Two segments that only share an end point do not
/// meet, whichever loops they are of.
bool segmentsMeet(const std::vector<std::pair<Vec2, Vec2>>& segments);

}  // namespace matmesh
