// The regions stage's layers (region_layers.hpp).
#include "scene/region_layers.hpp"

#include <matmesh/mat_sample.hpp>

namespace matmesh::viewer {

void buildRegionLayers(Scene& scene, const std::vector<MatDomain>& domains, double tolerance) {
  LayerStyle fill_style;
  fill_style.color = palette::kWhite;  // white: each region's own colour shows
  Layer& fills = scene.rebuild(layer::kRegions, "Regions", LayerZ::Regions, fill_style);
  fills.pickable = true;
  LayerStyle edge_style;
  edge_style.color = palette::kRegionEdges;
  edge_style.line_width_px = 1.0f;
  Layer& edges = scene.rebuild(layer::kRegionEdges, "Regions", LayerZ::MatEdges, edge_style);
  for (size_t d = 0; d < domains.size(); ++d) {
    const MedialAxis& m = domains[d].axis;
    if (!m.error.empty()) continue;
    for (size_t r = 0; r < m.regions.size(); ++r) {
      fills.fill_rings.push_back(sampleRegion(m, int(r), tolerance));
      fills.ring_colors.push_back(regionColor(m.regions[r].element));
      fills.ring_picks.push_back(PickId::voronoiRegion(int(d), int(r)));
    }
    for (size_t b = 0; b < m.branches.size(); ++b) {
      Polyline pl;
      for (const glm::dvec3& s : sampleBranch(m, int(b), tolerance)) pl.points.push_back({s.x, s.y});
      edges.lines.push_back(std::move(pl));
    }
  }
}

}  // namespace matmesh::viewer
