// The Help window: every shortcut and mouse gesture, in one table (F1 or H toggles it).
#include <imgui.h>

#include "app/viewer.hpp"
#include "panels/panels.hpp"

namespace matmesh::viewer {

void helpPanel(Viewer& v) {
  ViewerState& s = v.state();
  static constexpr const char* kRows[][2] = {
      {"wheel", "zoom about the pointer"},
      {"drag (view mode), right or middle drag", "pan"},
      {"click", "select the boundary element under the pointer"},
      {"F", "fit to view"},
      {"1 to 6", "stage: shape, offsets, medial axis, regions, subdomains, mesh"},
      {"Space (offsets)", "play / pause the grass-fire"},
      {"Left / Right (offsets)", "previous / next event"},
      {"hover an event row", "outline the event in the canvas; click: go to it"},
      {"= / -", "zoom in / out"},
      {"Tab", "show or hide the panels"},
      {"F1, H", "this help"},
      {"Ctrl+O", "type a path to open"},
      {"drop a file", "open it"},
      {"Ctrl+S", "save the shape as JSON"},
      {"P", "export a PNG screenshot"},
      {"Esc", "clear the selection (view mode)"},
      {"D", "draw mode on / off"},
      {"Ctrl+N", "new drawing"},
      {"E", "edit this shape in draw mode"},
      {"click (draw mode)", "add a vertex; on the first vertex: close the loop"},
      {"drag a vertex", "move it"},
      {"drag a diamond", "bend the edge into an arc (back near the chord: straight)"},
      {"right-click, Del", "delete the vertex under the pointer"},
      {"Enter / Esc", "close / drop the loop being drawn"},
      {"G", "snap to the grid on / off"},
      {"Ctrl+Z, Ctrl+Y", "undo, redo"},
      {"Ctrl+Q", "quit"},
  };
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, {0.5f, 0.5f});
  if (ImGui::Begin("Help", &s.show_help,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      for (const auto& row : kRows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row[0]);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row[1]);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace matmesh::viewer
