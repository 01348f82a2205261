// The Tuning section (subdomains and mesh stages): sliders for the parameters of the decomposition's
// processing rules (paper 4.2.2: the short-branch ratio R, the aspect ratio AR) and of the fine mesh
// (4.2.3: the size factor F of the radius function, the max-size bound H, the smoothing passes). A
// change reruns the pipeline on the worker from the first stage it belongs to; the picture on show
// stays until the new one arrives. Values are kept to the three digits the sliders show, so the
// `matmesh mesh` command line printed under them makes the same mesh, byte for byte.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/viewer.hpp"
#include "panels/panels.hpp"

namespace matmesh::viewer {
namespace {

// The value as the slider prints it ("%.3g"), so the command line reproduces it exactly.
double shown(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return std::strtod(text, nullptr);
}

bool slider(const char* label, double& value, double lo, double hi, bool logarithmic, const char* tip) {
  const double before = value;
  ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &lo, &hi, "%.3g",
                      logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
  value = shown(value);
  return value != before;
}

// The shortest text that reads back as the same double.
std::string exact(double v) {
  char text[32];
  for (int digits = 6; digits < 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) return text;
  }
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The --refine-near options of the targets (loops and elements: the command line makes no boxes).
std::string refineOptions(const std::vector<RefineTarget>& refine) {
  std::string out;
  for (const RefineTarget& t : refine)
    if (t.loop >= 0)
      out += " --refine-near " + std::to_string(t.loop) +
             (t.element >= 0 ? ":" + std::to_string(t.element) : "");
  return out.empty() ? out : out + " --refine-factor " + exact(refine.front().factor);
}

// `matmesh mesh` with every option the sliders set, each value exact.
std::string meshCommandLine(const ViewerState& s) {
  const pipeline::Params& p = s.params;
  return "matmesh mesh " + (s.doc.path.empty() ? std::string("INPUT") : s.doc.path) + " -o " + s.mesh_stem +
         "-mesh.msh --threshold-angle " + exact(p.mat.threshold_angle_deg) + " --max-aspect " +
         exact(p.decompose.max_aspect) + " --short-branch " + exact(p.decompose.short_branch) + " --size " +
         exact(p.mesh.size) + " --max-size " + exact(p.mesh.max_size) + " --smooth " +
         std::to_string(p.mesh.smooth) + refineOptions(p.mesh.refine);
}

}  // namespace

void tuningPanel(Viewer& v) {
  ViewerState& s = v.state();
  if (s.stage != Stage::Subdomains && s.stage != Stage::Mesh) return;
  if (!ImGui::CollapsingHeader("Tuning", ImGuiTreeNodeFlags_DefaultOpen)) return;
  pipeline::Params p = s.params;
  double diagonal = 0.0;
  for (const Shape& r : s.doc.regions) diagonal = std::max(diagonal, r.boundingBox().diagonal());
  ImGui::PushItemWidth(-ImGui::CalcTextSize("short branch R").x - ImGui::GetStyle().ItemInnerSpacing.x);
  bool changed = slider("max aspect AR", p.decompose.max_aspect, 1.0, 10.0, false,
                        "A piece narrower than this (its longer rib over its length) is merged (4.2.2)");
  changed |= slider("short branch R", p.decompose.short_branch, 0.0, 1.0, false,
                    "An MA branch shorter than R times its largest radius is short: its piece is merged");
  if (s.stage == Stage::Mesh) {
    changed |=
        slider("size F", p.mesh.size, 0.05, 2.0, true, "Node spacing as a fraction of the radius function");
    changed |= slider("max size H", p.mesh.max_size, 0.0, diagonal > 0 ? 0.25 * diagonal : 1.0, false,
                      "Upper bound on the edge length (0: none)");
    changed |= ImGui::SliderInt("smoothing", &p.mesh.smooth, 0, 20);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Smoothing passes (0: the strips as they are)");
  }
  ImGui::PopItemWidth();
  if (changed) v.setParams(p);
  const std::string command = meshCommandLine(s);
  ImGui::TextDisabled("the same mesh from a script:");
  ImGui::TextWrapped("%s", command.c_str());
  if (ImGui::SmallButton("Copy command line")) ImGui::SetClipboardText(command.c_str());
}

}  // namespace matmesh::viewer
