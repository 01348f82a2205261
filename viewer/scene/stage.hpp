// The stages the viewer shows (DESIGN.md's data flow): the shape, the grass-fire offsets, the medial
// axis, the Voronoi regions, the subdomains, the mesh. The shape's layers are always there; each later
// stage adds its own, and the layers of the stages not shown are emptied (their styles stay).
#pragma once

#include <matmesh/pipeline.hpp>
#include <optional>
#include <string_view>
#include <vector>

namespace matmesh::viewer {

enum class Stage { Shape, Offsets, Mat, Regions, Subdomains, Mesh };

inline constexpr Stage kAllStages[] = {Stage::Shape,   Stage::Offsets,    Stage::Mat,
                                       Stage::Regions, Stage::Subdomains, Stage::Mesh};

/// "shape", "offsets", "mat", "regions", "subdomains", "mesh": the command line's --stage values.
const char* stageName(Stage s);
std::optional<Stage> parseStage(std::string_view name);

/// Whether the stage shows the medial axis or a later result (and so needs the pipeline run).
inline bool needsMedialAxis(Stage s) { return s != Stage::Shape; }

/// The last pipeline stage a viewer stage needs (the shape stage needs none: Prepare).
inline pipeline::Stage pipelineUntil(Stage s) {
  return s == Stage::Mesh         ? pipeline::Stage::Mesh
         : s == Stage::Subdomains ? pipeline::Stage::Decompose
         : s == Stage::Shape      ? pipeline::Stage::Prepare
                                  : pipeline::Stage::Mat;
}

/// The layers a stage builds (none for the shape stage, whose layers are always shown).
std::vector<const char*> stageLayers(Stage s);

}  // namespace matmesh::viewer
