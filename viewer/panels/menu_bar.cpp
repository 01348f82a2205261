// The main menu bar: File (open, samples, recent, save, export: pictures, the medial axis, the mesh and
// the coarse mesh in every format `matmesh mesh` writes), View (and the stage), Draw and Help.
#include <imgui.h>

#include <filesystem>

#include "app/viewer.hpp"
#include "panels/panels.hpp"

namespace matmesh::viewer {

float menuBar(Viewer& v) {
  ViewerState& s = v.state();
  float height = 0.0f;
  if (!ImGui::BeginMainMenuBar()) return height;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) s.focus_path_field = true;
    if (ImGui::BeginMenu("Samples", !s.samples.empty())) {
      for (const auto& path : s.samples)
        if (ImGui::MenuItem(std::filesystem::path(path).filename().string().c_str())) v.open(path);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Recent", !s.recent.paths().empty())) {
      // Copy: opening a file reorders the list being walked.
      const auto recent = s.recent.paths();
      for (const auto& path : recent)
        if (ImGui::MenuItem(path.c_str())) v.open(path);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save as JSON", "Ctrl+S", false, !s.doc.regions.empty())) v.saveJson(s.save_path);
    if (ImGui::MenuItem("Export PNG", "P")) v.requestScreenshot(s.screenshot_path);
    const bool axis = s.mat && s.mat->error.empty();
    if (ImGui::MenuItem("Export medial axis as SVG", nullptr, false, axis))
      v.exportMedialAxis(s.mat_svg_path);
    if (ImGui::MenuItem("Export medial axis as JSON", nullptr, false, axis))
      v.exportMedialAxis(s.mat_json_path);
    if (ImGui::MenuItem("Export offset contours at h as SVG", nullptr, false, s.mat.has_value()))
      v.exportOffsets(s.offsets_svg_path);
    for (const bool coarse : {false, true}) {
      if (!ImGui::BeginMenu(coarse ? "Export coarse mesh" : "Export mesh", !s.doc.regions.empty())) continue;
      for (const char* ext : {".msh", ".vtu", ".obj", ".node", ".svg", ".json"}) {
        const std::string path = s.mesh_stem + (coarse ? "-coarse" : "-mesh") + ext;
        if (ImGui::MenuItem(path.c_str())) v.exportMesh(path, coarse);
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) s.quit = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit to view", "F")) v.fitView();
    if (ImGui::MenuItem("Zoom in", "=")) s.camera.zoomAbout(s.canvas.center(), 1.25);
    if (ImGui::MenuItem("Zoom out", "-")) s.camera.zoomAbout(s.canvas.center(), 1.0 / 1.25);
    ImGui::MenuItem("Panels", "Tab", &s.show_panels);
    ImGui::MenuItem("Grid", nullptr, &s.show_grid);
    ImGui::Separator();
    const char* labels[] = {"Shape", "Offsets", "Medial axis", "Regions", "Subdomains", "Mesh"};
    const char* keys[] = {"1", "2", "3", "4", "5", "6"};
    for (Stage st : kAllStages)
      if (ImGui::MenuItem(labels[int(st)], keys[int(st)], s.stage == st)) v.setStage(st);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Draw")) {
    const bool drawing = s.mode == Mode::Draw;
    if (ImGui::MenuItem("Draw mode", "D", drawing)) v.setMode(drawing ? Mode::View : Mode::Draw);
    if (ImGui::MenuItem("New drawing", "Ctrl+N")) v.startDrawing(false);
    if (ImGui::MenuItem("Edit this shape", "E", false, !s.doc.regions.empty())) v.startDrawing(true);
    ImGui::Separator();
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, drawing && s.tool.canUndo())) s.tool.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Y", false, drawing && s.tool.canRedo())) s.tool.redo();
    ImGui::MenuItem("Snap to grid", "G", &s.snap);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Shortcuts", "F1", &s.show_help);
    ImGui::EndMenu();
  }
  height = ImGui::GetWindowSize().y;
  ImGui::EndMainMenuBar();
  return height;
}

}  // namespace matmesh::viewer
