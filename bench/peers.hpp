// The peers our medial axis is measured against, on the integer polylines of an Input (inputs.hpp).
// Each function converts the loops to the peer's own input type first, then times only the peer's
// construction between probe.start() and probe.stop(); it returns "" or an error message.
#pragma once

#include <string>
#include <vector>

#include "inputs.hpp"
#include "isolate.hpp"

namespace matmesh::bench {

/// Boost.Polygon's boost::polygon::construct_voronoi of the loops' segments (int32 coordinates) into a
/// voronoi_diagram<double>: the whole-plane diagram, exterior included.
std::string runBoostVoronoi(const std::vector<IntLoop>& loops, Probe& probe);
const char* boostVersion();

/// Which traits CGAL's Segment_Delaunay_graph_2 runs with (both on Simple_cartesian<double>).
enum class CgalTraits {
  Filtered,  // Segment_Delaunay_graph_filtered_traits_without_intersections_2: exact (Gmpq) fallback
  Inexact,   // Segment_Delaunay_graph_traits_2<K, Field_with_sqrt_tag>: plain doubles, no filter
};
const char* cgalTraitsName(CgalTraits t);

/// CGAL's Segment_Delaunay_graph_2 of the loops' segments, built by insert_segments from the shared
/// vertices and the index pairs of the segments (points spatially sorted, then segments in loop order).
std::string runCgalSdg(const std::vector<IntLoop>& loops, CgalTraits traits, Probe& probe);
const char* cgalVersion();

}  // namespace matmesh::bench
