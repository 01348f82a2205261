// Layers of the `offsets` stage: the grass-fire at distance h (paper 3.2). The offset contours come
// from the core (offsetContours: exact lines and arcs cut from the Voronoi regions) and are drawn
// through the same tessellation as the boundary, so arcs look exact at any zoom; the burnt region is
// the shape minus what the contours enclose, filled by the even-odd rule over the shape's loops and
// the contours together. The event layer outlines one offset stage: its branch points, the disc of
// radius h at each (touching the elements that meet there) and those elements.
#pragma once

#include <vector>

#include "scene/mat_domain.hpp"

namespace matmesh::viewer {

namespace layer {
inline constexpr const char* kBurnt = "Burnt region";
inline constexpr const char* kContours = "Offset contours";
inline constexpr const char* kEvent = "Event";
}  // namespace layer

/// Rebuilds the burnt region and the contours at distance `h` of every domain without an error;
/// `tolerance` is the display tolerance (world units). h <= 0 burns nothing; from the largest radius on
/// everything is burnt. Returns the number of contours.
int buildOffsetLayers(Scene& scene, const std::vector<MatDomain>& domains, double h, double tolerance);

/// Rebuilds the event layer for `event` (empty when null).
void buildEventLayer(Scene& scene, const std::vector<MatDomain>& domains, const OffsetEvent* event,
                     double tolerance);

}  // namespace matmesh::viewer
