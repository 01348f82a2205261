// The Inspector section: a summary of the regions, the hovered (else the selected) boundary element
// with its ids, kind, end points and, for arcs, centre, radius and sweep, or medial axis item (MA
// branch or Voronoi edge, branch point, Voronoi region) with its ids, radius and the MAT elements
// involved, or subdomain (its element, MA branch, sides, length scale and the rules that changed it), or
// mesh triangle (its quality, subdomain and element); and the list of every element, where hovering a row
// highlights the element in the canvas (ImGui's Metrics window does the same).
#include <imgui.h>

#include <string>

#include "app/viewer.hpp"
#include "panels/panels.hpp"
#include "scene/mat_domain.hpp"
#include "scene/mesh_layers.hpp"
#include "scene/shape_layers.hpp"

namespace matmesh::viewer {
namespace {

// The validator's words (validate.hpp): "outer loop", "hole 1" for holes[0], elements counted from 1,
// so what the inspector says matches what an error message says.
std::string loopName(int loop) { return loop == 0 ? "outer loop" : "hole " + std::to_string(loop); }

void point(const char* label, Vec2 p) { ImGui::Text("%-8s (%.6g, %.6g)", label, p.x, p.y); }

void describe(const Element& e, const PickId& id) {
  ImGui::Text("region %d, %s, element %d", id.region + 1, loopName(id.loop).c_str(), id.element + 1);
  ImGui::TextDisabled("indices: region %d, loop %d, element %d", id.region, id.loop, id.element);
  switch (kindOf(e)) {
    case ElementKind::Line:
      ImGui::Text("kind     line");
      break;
    case ElementKind::Arc: {
      const Arc& a = std::get<Arc>(e);
      ImGui::Text("kind     arc, %s%s", a.ccw ? "counter-clockwise" : "clockwise",
                  a.isFullCircle() ? ", full circle" : "");
      point("centre", a.center);
      ImGui::Text("radius   %.6g", a.radius);
      ImGui::Text("sweep    %.4g deg", a.sweep() * 180.0 / kPi);
      break;
    }
    case ElementKind::Curve: {
      const Nurbs& c = std::get<Nurbs>(e);
      bool rational = false;
      for (double w : c.weights) rational = rational || w != 1.0;
      ImGui::Text("kind     curve, %s degree %d, %zu control points, %zu span(s)",
                  rational ? "rational" : "polynomial", c.degree, c.points.size(), c.spanBreaks().size() - 1);
      break;
    }
  }
  point("start", startPoint(e));
  point("end", endPoint(e));
  ImGui::Text("length   %.6g", length(e));
}

std::string ids(const SmallInts& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) out += ' ';
    out += std::to_string(v[i]);
  }
  return out;
}

void describeElements(const MedialAxis& m, const SmallInts& elements) {
  for (int e : elements) {
    const MatElement& el = m.elements[size_t(e)];
    static const char* kinds[] = {"line", "arc", "reflex vertex"};
    ImGui::BulletText("element %d: %s, %s, element %d", e, kinds[int(el.kind)], loopName(el.loop).c_str(),
                      el.element + 1);
  }
}

// Medial axis items, by the indices of the domain's MedialAxis (what `matmesh mat` writes).
bool describeMat(const std::vector<MatDomain>& domains, const PickId& id) {
  const MedialAxis* m = findAxis(domains, id);
  if (!m) return false;
  if (const MaBranch* b = findBranch(domains, id)) {
    ImGui::Text("%s %d of region %d", b->voronoi_edge ? "Voronoi edge" : "MA branch", id.index,
                id.region + 1);
    ImGui::Text("S(e%d, e%d), a %s", b->element_a, b->element_b, kindName(b->curve.kind));
    ImGui::Text("radius   %.6g at branch point %d .. %.6g at %d", b->radiusAt(0), b->start, b->radiusAt(1),
                b->end);
    describeElements(*m, {b->element_a, b->element_b});
    return true;
  }
  if (const BranchPoint* p = findBranchPoint(domains, id)) {
    ImGui::Text("%s branch point %d of region %d", kindName(p->kind), id.index, id.region + 1);
    point("position", p->position);
    ImGui::TextWrapped("radius   %.6g (the offset distance of its event)", p->h);
    ImGui::Text("branches %s", ids(p->branches).c_str());
    describeElements(*m, p->elements);
    return true;
  }
  if (const VoronoiRegion* r = findVoronoiRegion(domains, id)) {
    ImGui::TextWrapped("Voronoi region %d of region %d: the points nearest to", id.index, id.region + 1);
    describeElements(*m, {r->element});
    return true;
  }
  return false;
}

bool describeSubdomain(const std::vector<MatDomain>& domains, const PickId& id, bool before_rules) {
  const Subdomain* s = findSubdomain(domains, id);
  if (!s) return false;
  ImGui::Text("%d-sided subdomain %d of region %d%s", s->sides, id.index, id.region + 1,
              before_rules ? " (before the rules)" : "");
  const MedialAxis& m = domains[size_t(id.region)].axis;
  ImGui::Text("far side on %s %d",
              s->branch >= 0 && m.branches[size_t(s->branch)].voronoi_edge ? "Voronoi edge" : "MA branch",
              s->branch);
  ImGui::Text("length scale %.6g", s->length_scale);
  ImGui::Text("neighbours %s", ids(SmallInts(s->neighbours.begin(), s->neighbours.end())).c_str());
  if (s->rules == 0) ImGui::TextDisabled("no processing rule changed it");
  for (unsigned bits = s->rules; bits; bits &= bits - 1)
    ImGui::BulletText("rule: %s", ruleName(Rule(bits & ~(bits - 1))));
  describeElements(m, {s->element});
  return true;
}

bool describeTriangle(const std::vector<MatDomain>& domains, const PickId& id) {
  const auto t = findTriangle(domains, id);
  if (!t) return false;
  const Mesh& mesh = domains[size_t(id.region)].mesh;
  const TriangleQuality q = triangleQuality((*t)[0], (*t)[1], (*t)[2]);
  ImGui::Text("triangle %d of region %d", id.index, id.region + 1);
  ImGui::Text("radius ratio %.4g, min angle %.4g deg", q.radius_ratio, q.min_angle_deg);
  ImGui::Text("subdomain %d", mesh.triangle_subdomain[size_t(id.index)]);
  for (int c = 0; c < 3; ++c) point(c == 0 ? "corner" : "", (*t)[size_t(c)]);
  describeElements(domains[size_t(id.region)].axis, {mesh.triangle_element[size_t(id.index)]});
  return true;
}

}  // namespace

void inspectorPanel(Viewer& v) {
  if (!ImGui::CollapsingHeader("Inspector", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ViewerState& s = v.state();
  const auto& regions = s.doc.regions;
  size_t holes = 0, elements = 0;
  double area = 0.0;
  for (const Shape& r : regions) {
    holes += r.holes.size();
    elements += r.outer.elements.size();
    for (const Loop& h : r.holes) elements += h.elements.size();
    area += r.area();
  }
  ImGui::TextWrapped("%zu region(s), %zu hole(s), %zu element(s), area %.6g", regions.size(), holes, elements,
                     area);

  const PickId shown = s.hovered ? s.hovered : s.selected;
  ImGui::Separator();
  const std::vector<MatDomain>& domains = s.domains();
  if (const Element* e = findElement(regions, shown)) {
    ImGui::TextDisabled("%s", s.hovered ? "under the pointer" : "selected (Esc clears)");
    describe(*e, shown);
  } else if (findAxis(domains, shown)) {
    ImGui::TextDisabled("%s", s.hovered ? "under the pointer" : "selected (Esc clears)");
    if (!describeMat(domains, shown) && !describeSubdomain(s.subdomainDomains(), shown, s.before_rules))
      describeTriangle(domains, shown);
  } else {
    ImGui::TextDisabled(needsMedialAxis(s.stage) ? "hover or click an element, branch, branch point or region"
                                                 : "hover or click a boundary element");
  }
  ImGui::Separator();

  if (regions.empty() || !ImGui::TreeNode("Elements")) return;
  for (size_t r = 0; r < regions.size(); ++r) {
    const Shape& shape = regions[r];
    if (!ImGui::TreeNodeEx(("region " + std::to_string(r + 1)).c_str(),
                           regions.size() == 1 ? ImGuiTreeNodeFlags_DefaultOpen : 0))
      continue;
    for (int li = 0; li <= int(shape.holes.size()); ++li) {
      const Loop& loop = li == 0 ? shape.outer : shape.holes[size_t(li - 1)];
      const std::string label = loopName(li) + " (" + std::to_string(loop.elements.size()) + " elements)";
      if (!ImGui::TreeNode(label.c_str())) continue;
      // Only the visible rows: a glyph outline can have thousands of elements.
      ImGuiListClipper clipper;
      clipper.Begin(int(loop.elements.size()));
      while (clipper.Step()) {
        for (int ei = clipper.DisplayStart; ei < clipper.DisplayEnd; ++ei) {
          const PickId id = PickId::boundaryElement(int(r), li, ei);
          const std::string row =
              "element " + std::to_string(ei + 1) + "  " + kindName(kindOf(loop.elements[size_t(ei)]));
          if (ImGui::Selectable(row.c_str(), s.selected == id)) s.selected = id;
          if (ImGui::IsItemHovered()) s.hovered = id;
        }
      }
      ImGui::TreePop();
    }
    ImGui::TreePop();
  }
  ImGui::TreePop();
}

}  // namespace matmesh::viewer
