// Stage names and layers (stage.hpp).
#include "scene/stage.hpp"

#include "scene/mat_layers.hpp"
#include "scene/mesh_layers.hpp"
#include "scene/offset_layers.hpp"
#include "scene/region_layers.hpp"
#include "scene/subdomain_layers.hpp"

namespace matmesh::viewer {

const char* stageName(Stage s) {
  switch (s) {
    case Stage::Shape:
      return "shape";
    case Stage::Offsets:
      return "offsets";
    case Stage::Mat:
      return "mat";
    case Stage::Regions:
      return "regions";
    case Stage::Subdomains:
      return "subdomains";
    case Stage::Mesh:
      return "mesh";
  }
  return "?";
}

std::optional<Stage> parseStage(std::string_view name) {
  for (Stage s : kAllStages)
    if (name == stageName(s)) return s;
  return std::nullopt;
}

std::vector<const char*> stageLayers(Stage s) {
  switch (s) {
    case Stage::Shape:
      return {};
    case Stage::Offsets:
      return {layer::kBurnt, layer::kContours, layer::kEvent};
    case Stage::Mat:
      return {layer::kMaBranches,         layer::kVoronoiEdges, layer::kInitialPoints,
              layer::kIntermediatePoints, layer::kFinalPoints,  layer::kDisc};
    case Stage::Regions:
      return {layer::kRegions, layer::kRegionEdges};
    case Stage::Subdomains:
      return {layer::kSubdomains, layer::kSubdomainEdges, layer::kRibs, layer::kProjections,
              layer::kRuleMarks};
    case Stage::Mesh:
      return {layer::kMeshFill, layer::kMeshEdges, layer::kWorstTriangle, layer::kRefineTargets};
  }
  return {};
}

}  // namespace matmesh::viewer
