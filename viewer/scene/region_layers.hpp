// Layers of the `regions` stage: the Voronoi regions (paper 3.3-3.4), one face per boundary element,
// each filled in a colour of its own element (regionColor) and pickable by the point inside it, and
// their boundaries (MA branches and Voronoi edges alike) as thin lines. The region outlines are the
// core's samples of the half-edge cycles (mat_sample.hpp's sampleRegion).
#pragma once

#include <vector>

#include "scene/mat_domain.hpp"

namespace matmesh::viewer {

namespace layer {
inline constexpr const char* kRegions = "Voronoi regions";
inline constexpr const char* kRegionEdges = "Region boundaries";
}  // namespace layer

/// Rebuilds the region layers of every domain without an error; `tolerance` is the display tolerance
/// (world units).
void buildRegionLayers(Scene& scene, const std::vector<MatDomain>& domains, double tolerance);

}  // namespace matmesh::viewer
