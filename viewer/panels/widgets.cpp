// The panels' shared helpers (widgets.hpp).
#include "panels/widgets.hpp"

namespace matmesh::viewer {

void colorBar(Color (*ramp)(double), const char* left, const char* right) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = ImGui::GetTextLineHeight();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  constexpr int kSteps = 24;
  for (int i = 0; i < kSteps; ++i) {
    const float x0 = p.x + w * float(i) / kSteps, x1 = p.x + w * float(i + 1) / kSteps;
    const ImU32 a = toU32(ramp(double(i) / kSteps)), b = toU32(ramp(double(i + 1) / kSteps));
    dl->AddRectFilledMultiColor({x0, p.y}, {x1, p.y + h}, a, b, b, a);
  }
  ImGui::Dummy({w, h});
  ImGui::TextUnformatted(left);
  ImGui::SameLine(ImGui::GetContentRegionMax().x - ImGui::CalcTextSize(right).x);
  ImGui::TextUnformatted(right);
}

}  // namespace matmesh::viewer
