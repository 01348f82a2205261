// The Stage section: which stage is shown (shape, offsets, medial axis, regions, subdomains, mesh; keys
// 1 to 6), the
// medial axis parameters (threshold angle TA, paper 3.2, and the curve tolerance of the line and arc
// approximation) whose change re-runs the axis on the worker thread, a busy indicator and the time the
// last run took, and in the mat stage the legend of branch point kinds and the radius colour bar.
#include <imgui.h>

#include <cmath>

#include "app/viewer.hpp"
#include "panels/panels.hpp"
#include "panels/widgets.hpp"
#include "scene/mat_layers.hpp"

namespace matmesh::viewer {
namespace {

// A marker glyph in the text line, the shape and colour the canvas uses.
void legendMarker(MarkerShape shape, Color c) {
  const float size = ImGui::GetTextLineHeight();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const ImVec2 m{p.x + 0.5f * size, p.y + 0.5f * size};
  const float r = 0.35f * size;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  switch (shape) {
    case MarkerShape::Diamond:
      dl->AddQuadFilled({m.x, m.y - r}, {m.x + r, m.y}, {m.x, m.y + r}, {m.x - r, m.y}, toU32(c));
      break;
    case MarkerShape::Square:
      dl->AddRectFilled({m.x - r, m.y - r}, {m.x + r, m.y + r}, toU32(c));
      break;
    default:
      dl->AddCircleFilled(m, r, toU32(c));
      break;
  }
  ImGui::Dummy({size, size});
  ImGui::SameLine();
}

void legend(Viewer& v) {
  ViewerState& s = v.state();
  const BranchPoint::Kind kinds[] = {BranchPoint::Kind::Initial, BranchPoint::Kind::Intermediate,
                                     BranchPoint::Kind::Final};
  const char* words[] = {"initial: r has a local minimum (a split or a merge)",
                         "intermediate: offset fronts merge", "final: an offset contour vanishes"};
  for (int i = 0; i < 3; ++i) {
    const Layer* l = s.scene.find(branchPointLayer(kinds[i]));
    if (!l) continue;
    legendMarker(l->style.marker, l->style.color);
    ImGui::TextWrapped("%s (%zu)", words[i], l->markers.size());
  }
  // The radius colour bar, 0 to the largest radius.
  ImGui::TextUnformatted("MA branches by radius r");
  char right[32];
  std::snprintf(right, sizeof right, "%.4g", s.largest_radius);
  colorBar(radiusColor, "0", right);
}

}  // namespace

void stagePanel(Viewer& v) {
  ViewerState& s = v.state();
  if (!ImGui::CollapsingHeader("Stage", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const char* labels[] = {"Shape", "Offsets", "Axis", "Regions", "Subdomains", "Mesh"};
  for (Stage st : kAllStages) {
    if (st != Stage::Shape && st != Stage::Subdomains) ImGui::SameLine();
    if (ImGui::RadioButton(labels[int(st)], s.stage == st)) v.setStage(st);
  }
  if (!needsMedialAxis(s.stage)) return;

  ImGui::PushItemWidth(-ImGui::CalcTextSize("curve tolerance").x - ImGui::GetStyle().ItemInnerSpacing.x);
  float angle = float(s.params.mat.threshold_angle_deg);
  if (ImGui::SliderFloat("threshold angle", &angle, 90.0f, 180.0f, "%.1f deg")) v.setThresholdAngle(angle);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A convex vertex up to this material angle gets an MA branch (paper 3.2)");
  float tolerance = float(s.params.prepare.tolerances.curve);
  if (ImGui::SliderFloat("curve tolerance", &tolerance, 1e-6f, 1e-2f, "%.1e", ImGuiSliderFlags_Logarithmic))
    s.params.prepare.tolerances.curve = tolerance;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Line and arc approximation of curves, of the diagonal");
  ImGui::PopItemWidth();
  if (s.mat_busy) {
    static const char* kSpin[] = {"|", "/", "-", "\\"};
    ImGui::TextColored({1.0f, 0.8f, 0.3f, 1.0f}, "%s computing...", kSpin[int(ImGui::GetTime() * 8.0) % 4]);
  } else if (s.mat) {
    ImGui::TextDisabled("computed in %.1f ms (TA %.1f deg)", s.mat->ms,
                        s.mat->params().mat.threshold_angle_deg);
  }
  if (s.stage == Stage::Mat && s.mat) legend(v);
}

}  // namespace matmesh::viewer
