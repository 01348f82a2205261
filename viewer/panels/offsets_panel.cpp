// The Offsets section: the grass-fire (paper 3.2) at distance h. A slider from 0 to the largest radius,
// play and pause with a speed (playback moves h a step per frame, never by the clock, so a frame at a
// given h is reproducible), previous and next event (also ← and →), the number of contours at h, and
// the list of events, the offset stages H of eq. 8 with the kind and elements of their branch points:
// a click jumps to the event, hovering a row outlines it in the canvas.
#include <imgui.h>

#include <string>

#include "app/viewer.hpp"
#include "panels/panels.hpp"

namespace matmesh::viewer {
namespace {

std::string describeEvent(const MedialAxis& m, const OffsetStage& st) {
  std::string text;
  for (int id : st.branch_points) {
    const BranchPoint& p = m.branch_points[size_t(id)];
    if (!text.empty()) text += "; ";
    text += kindName(p.kind);
    text += " [";
    for (size_t i = 0; i < p.elements.size(); ++i) {
      if (i) text += ' ';
      text += std::to_string(p.elements[i]);
    }
    text += ']';
  }
  return text;
}

}  // namespace

void offsetsPanel(Viewer& v) {
  ViewerState& s = v.state();
  if (s.stage != Stage::Offsets || !ImGui::CollapsingHeader("Offsets", ImGuiTreeNodeFlags_DefaultOpen))
    return;
  if (!s.mat) {
    ImGui::TextDisabled(s.mat_busy ? "waiting for the medial axis..." : "no medial axis");
    return;
  }
  float h = float(std::max(s.offset_h, 0.0));
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("h").x - ImGui::GetStyle().ItemSpacing.x);
  if (ImGui::SliderFloat("h", &h, 0.0f, float(s.largest_radius), "%.5g")) {
    s.offset_h = h;
    s.playing = false;
  }
  if (ImGui::Button("<")) v.stepEvent(false);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("previous event (Left)");
  ImGui::SameLine();
  if (ImGui::Button(s.playing ? "pause" : "play")) v.togglePlay();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space");
  ImGui::SameLine();
  if (ImGui::Button(">")) v.stepEvent(true);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("next event (Right)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::SliderFloat("##speed", &s.play_speed, 0.1f, 10.0f, "speed %.1fx", ImGuiSliderFlags_Logarithmic);
  ImGui::Text("%d contour(s) at h = %.6g of %.6g", s.contours, std::max(s.offset_h, 0.0), s.largest_radius);

  ImGui::TextDisabled("events (offset stages)");
  const float rows = 10.0f;
  if (ImGui::BeginTable("events", 3,
                        ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV |
                            ImGuiTableFlags_SizingStretchProp,
                        {0.0f, rows * ImGui::GetTextLineHeightWithSpacing()})) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("h", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("region", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("branch points: kind [elements]");
    ImGui::TableHeadersRow();
    ImGuiListClipper clipper;
    clipper.Begin(int(s.events.size()));
    while (clipper.Step()) {
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const OffsetEvent& e = s.events[size_t(i)];
        const MedialAxis& m = s.mat->domains()[size_t(e.domain)].axis;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::PushID(i);
        char label[32];
        std::snprintf(label, sizeof label, "%.5g", e.h);
        if (ImGui::Selectable(label, std::abs(s.offset_h - e.h) <= 1e-12 * s.largest_radius,
                              ImGuiSelectableFlags_SpanAllColumns)) {
          s.offset_h = e.h;
          s.playing = false;
        }
        if (ImGui::IsItemHovered()) s.hovered_event = i;
        ImGui::PopID();
        ImGui::TableNextColumn();
        ImGui::Text("%d", e.domain + 1);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(describeEvent(m, m.stages[size_t(e.stage)]).c_str());
      }
    }
    ImGui::EndTable();
  }
}

}  // namespace matmesh::viewer
