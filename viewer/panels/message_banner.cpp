// Messages over the canvas, where a person is looking: the reader's error when a file fails to load
// (the previous shape stays), in draw mode the validator's message while the drawing is invalid, and
// the medial axis engine's error (MedialAxis::error, naming the region) in the stages that show it.
#include <imgui.h>

#include "app/viewer.hpp"
#include "panels/panels.hpp"

namespace matmesh::viewer {

void messageBanner(Viewer& v) {
  ViewerState& s = v.state();
  const bool draw_problem = s.mode == Mode::Draw && !s.check.problem.empty();
  const bool mat_problem = needsMedialAxis(s.stage) && !s.mat_error.empty();
  if (s.load_error.empty() && !draw_problem && !mat_problem) return;
  const ImGuiIO& io = ImGui::GetIO();
  const float fbs = io.DisplayFramebufferScale.x;
  const float x = float(s.canvas.min.x) / fbs + 12.0f, y = float(s.canvas.min.y) / fbs + 12.0f;
  ImGui::SetNextWindowPos({x, y});
  ImGui::SetNextWindowSizeConstraints({0, 0}, {float(s.canvas.size().x) / fbs - 24.0f, 400.0f});
  ImGui::PushStyleColor(ImGuiCol_WindowBg, {palette::kBanner.r, palette::kBanner.g, palette::kBanner.b,
                                            palette::kBanner.a});
  constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                     ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("##banner", nullptr, flags)) {
    if (!s.load_error.empty()) {
      ImGui::TextUnformatted("Could not open the file:");
      ImGui::TextWrapped("%s", s.load_error.c_str());
      if (ImGui::SmallButton("Dismiss")) s.load_error.clear();
    } else if (draw_problem) {
      ImGui::TextWrapped("Invalid shape: %s", s.check.problem.c_str());
    } else {
      ImGui::TextUnformatted("The medial axis failed:");
      ImGui::TextWrapped("%s", s.mat_error.c_str());
      if (ImGui::SmallButton("Dismiss")) s.mat_error.clear();
    }
  }
  ImGui::End();
  ImGui::PopStyleColor();
}

}  // namespace matmesh::viewer
