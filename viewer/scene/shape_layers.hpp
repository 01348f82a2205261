// Layers of the `shape` stage: what a person sees of the input before any medial axis exists. The
// region fill, the boundary split by element kind (the MAT sees lines and arcs, so curves stand out),
// the element end points, and the line/arc approximation of every free-form curve that the medial axis
// will work on (paper 3.2; hidden until asked for). Hover and selection overlays copy the picked
// element's polylines into their own layers so they draw on top in their own colour.
#pragma once

#include <matmesh/shape.hpp>
#include <vector>

#include "scene/scene.hpp"

namespace matmesh::viewer {

/// Layer names, shared by the panels, the command line's `--hide` and the tests.
namespace layer {
inline constexpr const char* kFill = "Region fill";
inline constexpr const char* kLines = "Lines";
inline constexpr const char* kArcs = "Arcs";
inline constexpr const char* kCurves = "Curves";
inline constexpr const char* kEnds = "Element ends";
inline constexpr const char* kApproximation = "Curve approximation";
inline constexpr const char* kApproximationJoints = "Approximation joints";
inline constexpr const char* kHover = "Hover";
inline constexpr const char* kSelection = "Selection";
}  // namespace layer

/// The element a pick id names, or nullptr when the id does not name a boundary element of `regions`.
const Element* findElement(const std::vector<Shape>& regions, const PickId& id);

/// Rebuilds the shape layers for `regions`. `tolerance` (world units) is how far the drawn polylines
/// may stray from the elements: a fraction of a pixel at the current zoom. `curve_tolerance` is the
/// approximation tolerance relative to each region's bounding-box diagonal (approximate.hpp), `boundary`
/// overrides the colour of all boundary kinds (the draw mode's red for an invalid shape) when set.
void buildShapeLayers(Scene& scene, const std::vector<Shape>& regions, double tolerance,
                      double curve_tolerance);

/// Rebuilds the overlay `name` (layer::kHover or layer::kSelection) from what the pickable layers hold
/// for `id`: its polylines (in the overlay's colour, with markers at their two ends), its markers and
/// the outlines of its rings; empty when `id` is none.
void buildHighlight(Scene& scene, const char* name, const PickId& id);

}  // namespace matmesh::viewer
