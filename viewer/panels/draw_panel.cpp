// The Draw section: start a drawing (empty, or from the current shape), the tools' state (snap, grid
// spacing, undo and redo), the validator's verdict on the drawing, and saving it as JSON.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/viewer.hpp"
#include "panels/panels.hpp"

namespace matmesh::viewer {

void drawPanel(Viewer& v) {
  ViewerState& s = v.state();
  const bool drawing = s.mode == Mode::Draw;
  if (drawing) ImGui::SetNextItemOpen(true);  // the tools belong on screen while drawing
  if (!ImGui::CollapsingHeader("Draw")) return;
  if (!drawing) {
    if (ImGui::Button("New drawing")) v.startDrawing(false);
    ImGui::SameLine();
    ImGui::BeginDisabled(s.doc.regions.empty());
    if (ImGui::Button("Edit this shape")) v.startDrawing(true);
    ImGui::EndDisabled();
    if (s.tool.draft().loops.size() && ImGui::Button("Continue the drawing")) v.setMode(Mode::Draw);
    ImGui::TextDisabled("curves become arcs and lines when edited");
    return;
  }
  if (ImGui::Button("Done")) v.setMode(Mode::View);
  ImGui::SameLine();
  if (ImGui::Button("New")) v.startDrawing(false);
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.tool.canUndo());
  if (ImGui::Button("Undo")) s.tool.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.tool.canRedo());
  if (ImGui::Button("Redo")) s.tool.redo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(s.tool.openLoop() < 0);
  if (ImGui::Button("Close loop")) s.tool.closeOpenLoop();
  ImGui::EndDisabled();

  ImGui::Checkbox("Snap to grid (G)", &s.snap);
  ImGui::SetNextItemWidth(120.0f * ImGui::GetFontSize() / 13.0f);
  ImGui::InputDouble("grid spacing (0: follows zoom)", &s.grid_spacing, 0.0, 0.0, "%.6g");
  if (s.grid_spacing < 0) s.grid_spacing = 0;

  size_t vertices = 0;
  for (const DraftLoop& l : s.tool.draft().loops) vertices += l.points.size();
  ImGui::Text("%zu loop(s), %zu vertices", s.tool.draft().loops.size(), vertices);
  if (!s.check.problem.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
    ImGui::TextWrapped("invalid: %s", s.check.problem.c_str());
    ImGui::PopStyleColor();
  } else if (!s.check.regions.empty()) {
    double area = 0;
    for (const Shape& r : s.check.regions) area += r.area();
    ImGui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1.0f), "valid: %zu region(s), area %.6g",
                       s.check.regions.size(), area);
  }
  if (!s.check.note.empty()) ImGui::TextWrapped("%s", s.check.note.c_str());

  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Save").x - 2 * ImGui::GetStyle().FramePadding.x -
                          ImGui::GetStyle().ItemSpacing.x);
  ImGui::InputText("##drawing-path", &s.save_path);
  ImGui::SameLine();
  ImGui::BeginDisabled(s.doc.regions.empty());
  if (ImGui::Button("Save")) v.saveJson(s.save_path);
  ImGui::EndDisabled();
  ImGui::TextDisabled(
      "click: add vertex  drag: move  drag a diamond: bend\n"
      "right-click or Del: delete  Enter: close  Esc: drop loop");
}

}  // namespace matmesh::viewer
