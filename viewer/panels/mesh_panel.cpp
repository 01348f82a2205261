// The Mesh section (mesh stage): the measure the triangles are coloured by (radius ratio or minimum
// angle) with its colour bar, a histogram of it over every triangle, and the worst triangles: hovering a
// row highlights the triangle in the canvas, clicking it flies the view there.
#include <imgui.h>

#include <cstdio>

#include "app/viewer.hpp"
#include "panels/panels.hpp"
#include "panels/widgets.hpp"

namespace matmesh::viewer {

void meshPanel(Viewer& v) {
  ViewerState& s = v.state();
  if (s.stage != Stage::Mesh) return;
  if (!ImGui::CollapsingHeader("Mesh", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int measure = int(s.quality);
  ImGui::RadioButton("radius ratio", &measure, int(QualityMeasure::RadiusRatio));
  ImGui::SameLine();
  ImGui::RadioButton("min angle", &measure, int(QualityMeasure::MinAngle));
  s.quality = QualityMeasure(measure);
  const MeshSummary& m = s.mesh_summary;
  const bool degrees = m.measure == QualityMeasure::MinAngle;
  colorBar(qualityColor, "0", degrees ? "60 deg" : "1");
  if (m.triangles == 0) {
    ImGui::TextDisabled("no mesh");
    return;
  }
  ImGui::Text("%zu triangles, %zu nodes", m.triangles, m.nodes);
  ImGui::TextWrapped("%s min %.4g  mean %.4g  max %.4g", qualityName(m.measure), m.min, m.mean, m.max);
  float bins[kHistogramBins];
  float highest = 0.0f;
  for (int i = 0; i < kHistogramBins; ++i)
    highest = std::max(highest, bins[i] = float(m.histogram[size_t(i)]));
  ImGui::PlotHistogram("##quality", bins, kHistogramBins, 0, nullptr, 0.0f, highest,
                       {ImGui::GetContentRegionAvail().x, 5.0f * ImGui::GetTextLineHeight()});
  ImGui::TextDisabled("worst triangles (click: fly there)");
  for (const auto& [id, value] : m.worst) {
    char row[96];
    std::snprintf(row, sizeof row, "%.4g%s  triangle %d of region %d", value, degrees ? " deg" : "", id.index,
                  id.region + 1);
    if (ImGui::Selectable(row, s.selected == id)) v.flyTo(id);
    if (ImGui::IsItemHovered()) s.hovered = id;
  }
}

}  // namespace matmesh::viewer
