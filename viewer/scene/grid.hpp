// The drawing grid: spacing chosen from the zoom (1-2-5 steps, like a ruler), snapping, and its two
// layers. Shown while drawing so snapped vertices land visibly on grid points.
#pragma once

#include "scene/scene.hpp"

namespace matmesh::viewer {

namespace layer {
inline constexpr const char* kGrid = "Grid";
inline constexpr const char* kGridAxes = "Grid axes";
}  // namespace layer

/// The smallest spacing of the form {1, 2, 5}·10^k world units that is at least `min_px` pixels apart
/// at `scale` pixels per unit.
double autoGridSpacing(double scale, double min_px = 24.0);

/// The grid point nearest to `p`.
Vec2 snapToGrid(Vec2 p, double spacing);

/// Rebuilds layer::kGrid (lines every `spacing` across the visible world) and layer::kGridAxes (x = 0
/// and y = 0); both are cleared when `show` is false or the grid would be denser than a line every 4
/// pixels (a spacing typed in by hand at a far zoom).
void buildGrid(Scene& scene, const Camera& camera, double spacing, bool show);

}  // namespace matmesh::viewer
