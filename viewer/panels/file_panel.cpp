// The File section: a path text field, a listing of a folder (click a folder to enter it, a shape file
// to open it), the shipped samples, recent files, and where Save and Export write.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>

#include "app/files.hpp"
#include "app/viewer.hpp"
#include "panels/panels.hpp"

namespace matmesh::viewer {

namespace fs = std::filesystem;

namespace {

std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

void openOrEnter(Viewer& v, const std::string& path) {
  ViewerState& s = v.state();
  std::error_code ec;
  if (fs::is_directory(path, ec))
    s.browse_dir = fs::absolute(path, ec).lexically_normal().string();
  else
    v.open(path);
}

}  // namespace

void filePanel(Viewer& v) {
  ViewerState& s = v.state();
  if (s.focus_path_field) ImGui::SetNextItemOpen(true);
  if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return;

  ImGui::TextDisabled("%s", s.doc.path.empty() ? s.doc.name.c_str() : s.doc.path.c_str());
  if (s.focus_path_field) {
    ImGui::SetKeyboardFocusHere();
    s.focus_path_field = false;
  }
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Open").x - 2 * ImGui::GetStyle().FramePadding.x -
                          ImGui::GetStyle().ItemSpacing.x);
  const bool enter = ImGui::InputTextWithHint("##path", "file or folder path", &s.path_field,
                                              ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || enter) && !s.path_field.empty()) openOrEnter(v, s.path_field);

  if (s.listed_dir != s.browse_dir) {
    s.listed_dir = s.browse_dir;
    s.listed_folders = listFolders(s.browse_dir);
    s.listed_files = listShapeFiles(s.browse_dir);
  }
  if (ImGui::SmallButton("refresh")) s.listed_dir.clear();  // files saved since show up
  ImGui::SameLine();
  ImGui::TextWrapped("%s", s.browse_dir.c_str());
  const float rows = 8.0f;
  if (ImGui::BeginChild("##listing", {0.0f, rows * ImGui::GetTextLineHeightWithSpacing()}, true)) {
    if (ImGui::Selectable("../")) s.browse_dir = fs::path(s.browse_dir).parent_path().string();
    for (const auto& dir : s.listed_folders)
      if (ImGui::Selectable((fileName(dir) + "/").c_str())) s.browse_dir = dir;
    std::string chosen;
    for (const auto& file : s.listed_files)
      if (ImGui::Selectable(fileName(file).c_str(), file == s.doc.path)) chosen = file;
    if (!chosen.empty()) v.open(chosen);
  }
  ImGui::EndChild();
  ImGui::TextDisabled("or drop a file on the window");

  if (!s.samples.empty() && ImGui::TreeNode("Samples")) {
    for (const auto& path : s.samples)
      if (ImGui::Selectable(fileName(path).c_str(), path == s.doc.path)) v.open(path);
    ImGui::TreePop();
  }
  if (!s.recent.paths().empty() && ImGui::TreeNode("Recent files")) {
    const auto recent = s.recent.paths();  // opening reorders the list
    for (const auto& path : recent)
      if (ImGui::Selectable(path.c_str())) v.open(path);
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("Save and export")) {
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##save", &s.save_path);
    ImGui::BeginDisabled(s.doc.regions.empty());
    if (ImGui::Button("Save shape as JSON")) v.saveJson(s.save_path);
    ImGui::EndDisabled();
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##png", &s.screenshot_path);
    if (ImGui::Button("Export PNG screenshot")) v.requestScreenshot(s.screenshot_path);
    ImGui::TreePop();
  }
}

}  // namespace matmesh::viewer
