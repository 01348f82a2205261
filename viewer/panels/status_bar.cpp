// The status line: pointer coordinates in world units, zoom, what is shown, frame time, in the mesh stage
// the counts and the quality's minimum, maximum and mean, whether the pipeline is running, last message
// (which says how long the last run took).
#include <imgui.h>

#include "app/viewer.hpp"
#include "panels/panels.hpp"

namespace matmesh::viewer {

float statusBar(Viewer& v) {
  const ViewerState& s = v.state();
  const ImGuiIO& io = ImGui::GetIO();
  const float height = ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y;
  ImGui::SetNextWindowPos({0.0f, io.DisplaySize.y - height});
  ImGui::SetNextWindowSize({io.DisplaySize.x, height});
  constexpr ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
      ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8.0f, 4.0f});
  if (ImGui::Begin("##status", nullptr, flags)) {
    if (s.pointer)
      ImGui::Text("x %11.5g  y %11.5g", s.pointer->x, s.pointer->y);
    else
      ImGui::TextDisabled("x %11s  y %11s", "-", "-");
    ImGui::SameLine(0, 24);
    ImGui::Text("%.4g px/unit", s.camera.scale());
    ImGui::SameLine(0, 24);
    ImGui::Text("%s%s", s.mode == Mode::Draw ? "draw: " : "",
                s.doc.name.empty() ? "(nothing open)" : s.doc.name.c_str());
    ImGui::SameLine(0, 24);
    ImGui::Text("%.1f ms", s.frame_ms);
    if (const MeshSummary& m = s.mesh_summary; s.stage == Stage::Mesh && m.triangles > 0) {
      ImGui::SameLine(0, 24);
      ImGui::Text("%zu triangles, %zu nodes; %s min %.3g max %.3g mean %.3g", m.triangles, m.nodes,
                  qualityName(m.measure), m.min, m.max, m.mean);
    }
    if (s.mat_busy) {
      ImGui::SameLine(0, 24);
      ImGui::TextColored({1.0f, 0.8f, 0.3f, 1.0f}, "computing...");
    }
    if (!s.message.text.empty()) {
      ImGui::SameLine(0, 24);
      const ImVec4 color = s.message.level == Message::Level::Error     ? ImVec4(1.0f, 0.4f, 0.35f, 1.0f)
                           : s.message.level == Message::Level::Warning ? ImVec4(1.0f, 0.8f, 0.3f, 1.0f)
                                                                        : ImVec4(0.7f, 0.7f, 0.7f, 1.0f);
      ImGui::TextColored(color, "%s", s.message.text.c_str());
    }
  }
  ImGui::End();
  ImGui::PopStyleVar();
  return height;
}

}  // namespace matmesh::viewer
