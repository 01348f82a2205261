// The stages the viewer shows (DESIGN.md's data flow): the shape, the grass-fire offsets, the medial
// axis, the Voronoi regions. The shape's layers are always there; each later stage adds its own, and
// the layers of the stages not shown are emptied (their styles stay).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace matmesh::viewer {

enum class Stage { Shape, Offsets, Mat, Regions };

inline constexpr Stage kAllStages[] = {Stage::Shape, Stage::Offsets, Stage::Mat, Stage::Regions};

/// "shape", "offsets", "mat", "regions": the command line's --stage values.
const char* stageName(Stage s);
std::optional<Stage> parseStage(std::string_view name);

/// Whether the stage shows the medial axis (and so needs it computed).
inline bool needsMedialAxis(Stage s) { return s != Stage::Shape; }

/// The layers a stage builds (none for the shape stage, whose layers are always shown).
std::vector<const char*> stageLayers(Stage s);

}  // namespace matmesh::viewer
