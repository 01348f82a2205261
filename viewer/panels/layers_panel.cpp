// The Layers section: per layer a visibility box, a colour swatch, the name with its item count, and
// the line width or marker size. Grouped by the stage that builds them (Shape, Draw, Overlay), so the
// offset, medial axis and region layers get their own headings when those stages arrive.
#include <imgui.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/viewer.hpp"
#include "panels/panels.hpp"

namespace matmesh::viewer {

void layersPanel(Viewer& v) {
  if (!ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen)) return;
  std::list<Layer>& layers = v.state().scene.layers();
  std::vector<std::string> groups;
  for (const Layer& l : layers)
    if (std::find(groups.begin(), groups.end(), l.group) == groups.end()) groups.push_back(l.group);
  const float size_width = ImGui::CalcTextSize("00.0 px").x + 2.0f * ImGui::GetStyle().FramePadding.x;
  for (const std::string& group : groups) {
    ImGui::TextDisabled("%s", group.c_str());
    for (Layer& l : layers) {
      if (l.group != group) continue;
      ImGui::PushID(l.name.c_str());
      ImGui::Checkbox("##visible", &l.style.visible);
      ImGui::SameLine();
      ImGui::ColorEdit4(
          "##color", &l.style.color.r,
          ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_AlphaBar | ImGuiColorEditFlags_AlphaPreviewHalf);
      ImGui::SameLine();
      const size_t count = l.lines.size() + l.markers.size() + l.fill_rings.size();
      if (count == 0)
        ImGui::TextDisabled("%s", l.name.c_str());
      else
        ImGui::Text("%s (%zu)", l.name.c_str(), count);
      if (!l.lines.empty() || !l.markers.empty()) {
        ImGui::SameLine(ImGui::GetContentRegionMax().x - size_width);
        ImGui::SetNextItemWidth(size_width);
        if (!l.lines.empty())
          ImGui::DragFloat("##width", &l.style.line_width_px, 0.05f, 0.5f, 16.0f, "%.1f px");
        else
          ImGui::DragFloat("##size", &l.style.marker_size_px, 0.1f, 2.0f, 32.0f, "%.0f px");
      }
      ImGui::PopID();
    }
  }
}

}  // namespace matmesh::viewer
