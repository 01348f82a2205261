// Messages over the canvas, where a person is looking: the reader's error when a file fails to load
// (the previous shape stays), in draw mode the validator's message while the drawing is invalid, and
// the pipeline's error (the medial axis engine's MedialAxis::error, the decomposition's, the mesh's, or
// a preparation's with the parameters as tuned, naming the region) in the stages that show it, saying
// when the last good result stays on show.
#include <imgui.h>

#include <algorithm>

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
  ImGui::PushStyleColor(ImGuiCol_WindowBg,
                        {palette::kBanner.r, palette::kBanner.g, palette::kBanner.b, palette::kBanner.a});
  constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                     ImGuiWindowFlags_NoMove;
  // A fixed wrap width: wrapped text in a window that sizes itself would collapse to a narrow column.
  const float wrap = std::min(float(s.canvas.size().x) / fbs - 48.0f, 34.0f * ImGui::GetFontSize());
  if (ImGui::Begin("##banner", nullptr, flags)) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + wrap);
    if (!s.load_error.empty()) {
      ImGui::TextUnformatted("Could not open the file:");
      ImGui::TextUnformatted(s.load_error.c_str());
      if (ImGui::SmallButton("Dismiss")) s.load_error.clear();
    } else if (draw_problem) {
      ImGui::Text("Invalid shape: %s", s.check.problem.c_str());
    } else {
      const bool later = s.stage == Stage::Subdomains || s.stage == Stage::Mesh;
      ImGui::TextUnformatted(s.mat && s.mat->kept ? "These parameters failed; the last good result stays:"
                             : later              ? "The pipeline failed:"
                                                  : "The medial axis failed:");
      ImGui::TextUnformatted(s.mat_error.c_str());
      if (ImGui::SmallButton("Dismiss")) s.mat_error.clear();
    }
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
  ImGui::PopStyleColor();
}

}  // namespace matmesh::viewer
