// Layers of the draw mode: the draft's edges (red while the validator has a problem with the closed
// loops), its vertices and bend handles, the next edge from the open loop's last vertex to the
// pointer, the handle under the pointer, and the edge the validator's message names.
#pragma once

#include <optional>

#include "scene/draft.hpp"
#include "scene/draw_tool.hpp"
#include "scene/scene.hpp"

namespace matmesh::viewer {

namespace layer {
inline constexpr const char* kDraftEdges = "Draft edges";
inline constexpr const char* kDraftInvalid = "Invalid edges";
inline constexpr const char* kDraftProblem = "Problem";
inline constexpr const char* kDraftVertices = "Vertices";
inline constexpr const char* kDraftHandles = "Bend handles";
inline constexpr const char* kDraftNext = "Next edge";
inline constexpr const char* kDraftHover = "Handle under pointer";
}  // namespace layer

/// Rebuilds the draw-mode layers. `pointer` is the (snapped) world point under the mouse when it is
/// over the canvas; `tolerance` the display tolerance for bent edges (world units).
void buildDraftLayers(Scene& scene, const Draft& draft, const DraftCheck& check, Handle hovered,
                      std::optional<Vec2> pointer, double tolerance);

/// Empties the draw-mode layers (leaving draw mode).
void clearDraftLayers(Scene& scene);

}  // namespace matmesh::viewer
