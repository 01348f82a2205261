// The Subdomains section (subdomains stage): the fill by number of sides or by length scale (with its
// colour bar), the decomposition before or after the processing rules of paper 4.2.2 (before: as the
// coarse mesh makes it, without merging narrow pieces), and the legend of the rules' outline colours
// with how many subdomains each rule changed.
#include <imgui.h>

#include <bit>
#include <cstdio>

#include "app/viewer.hpp"
#include "panels/panels.hpp"
#include "panels/widgets.hpp"

namespace matmesh::viewer {

void subdomainsPanel(Viewer& v) {
  ViewerState& s = v.state();
  if (s.stage != Stage::Subdomains) return;
  if (!ImGui::CollapsingHeader("Subdomains", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int coloring = int(s.subdomain_coloring);
  ImGui::RadioButton("by sides", &coloring, int(SubdomainColoring::Sides));
  ImGui::SameLine();
  ImGui::RadioButton("by length scale", &coloring, int(SubdomainColoring::LengthScale));
  s.subdomain_coloring = SubdomainColoring(coloring);
  ImGui::Checkbox("before the processing rules", &s.before_rules);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The decomposition without merging narrow pieces (as the coarse mesh is made)");

  const std::vector<MatDomain>& domains = s.subdomainDomains();
  int sides[2] = {0, 0}, touched[kRuleCount] = {};
  for (const MatDomain& d : domains)
    for (const Subdomain& sd : d.decomposition.subdomains) {
      ++sides[sd.sides == 3 ? 0 : 1];
      for (unsigned bits = sd.rules; bits; bits &= bits - 1) ++touched[std::countr_zero(bits)];
    }
  if (s.subdomain_coloring == SubdomainColoring::Sides) {
    ImGui::TextColored({palette::kThreeSided.r, palette::kThreeSided.g, palette::kThreeSided.b, 1.0f},
                       "three-sided: %d", sides[0]);
    ImGui::SameLine();
    ImGui::TextColored({palette::kFourSided.r, palette::kFourSided.g, palette::kFourSided.b, 1.0f},
                       "four-sided: %d", sides[1]);
  } else {
    ImGui::TextUnformatted("length scale (largest r on the subdomain)");
    char right[32];
    std::snprintf(right, sizeof right, "%.4g", s.largest_length_scale);
    colorBar(radiusColor, "0", right);
  }
  ImGui::TextDisabled("outlined: changed by a rule");
  const Rule rules[kRuleCount] = {Rule::MergedShortBranch, Rule::MergedNarrowTriangle,
                                  Rule::JoinedShortElements, Rule::RemovedReflexRegion,
                                  Rule::KilledShortBranch};
  for (int i = 0; i < kRuleCount; ++i) {
    const Color c = ruleColor(i);
    ImGui::TextColored({c.r, c.g, c.b, 1.0f}, "%s: %d", ruleName(rules[i]), touched[i]);
  }
}

}  // namespace matmesh::viewer
