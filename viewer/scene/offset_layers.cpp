// The offsets stage's layers (offset_layers.hpp).
#include "scene/offset_layers.hpp"

#include "scene/tessellate.hpp"

namespace matmesh::viewer {
namespace {

std::vector<Vec2> ring(const Loop& loop, double tolerance) {
  std::vector<Vec2> out;
  for (const Element& e : loop.elements) appendTessellation(out, e, tolerance);
  return out;
}

}  // namespace

int buildOffsetLayers(Scene& scene, const std::vector<MatDomain>& domains, double h, double tolerance) {
  LayerStyle burnt_style;
  burnt_style.color = palette::kBurnt;
  Layer& burnt = scene.rebuild(layer::kBurnt, "Offsets", LayerZ::Burnt, burnt_style);
  LayerStyle contour_style;
  contour_style.color = palette::kContours;
  Layer& contours = scene.rebuild(layer::kContours, "Offsets", LayerZ::Contours, contour_style);
  if (!(h > 0)) return 0;
  int count = 0;
  for (const MatDomain& d : domains) {
    if (!d.axis.error.empty()) continue;
    burnt.fill_rings.push_back(ring(d.shape.outer, tolerance));
    for (const Loop& hole : d.shape.holes) burnt.fill_rings.push_back(ring(hole, tolerance));
    for (const OffsetContour& c : offsetContours(d.axis, h)) {
      Polyline pl;
      pl.points = ring(c.loop, tolerance);
      pl.closed = true;
      burnt.fill_rings.push_back(pl.points);
      contours.lines.push_back(std::move(pl));
      ++count;
    }
  }
  return count;
}

void buildEventLayer(Scene& scene, const std::vector<MatDomain>& domains, const OffsetEvent* event,
                     double tolerance) {
  LayerStyle style;
  style.color = palette::kEvent;
  style.line_width_px = 2.5f;
  style.marker = MarkerShape::Ring;
  style.marker_size_px = 14.0f;
  Layer& out = scene.rebuild(layer::kEvent, "Offsets", LayerZ::Event, style);
  if (!event || event->domain < 0 || event->domain >= int(domains.size())) return;
  const MedialAxis& m = domains[size_t(event->domain)].axis;
  if (event->stage < 0 || event->stage >= int(m.stages.size())) return;
  for (int id : m.stages[size_t(event->stage)].branch_points) {
    const BranchPoint& p = m.branch_points[size_t(id)];
    out.markers.push_back({p.position, {}});
    if (p.h > 0) out.lines.push_back({tessellate(Arc::circle(p.position, p.h), tolerance), false, {}, {}});
    for (int e : p.elements) {
      const MatElement& el = m.elements[size_t(e)];
      if (el.kind == MatElement::Kind::ReflexVertex)
        out.markers.push_back({el.center, {}});
      else
        out.lines.push_back({tessellate(elementGeometry(el), tolerance), false, {}, {}});
    }
  }
}

}  // namespace matmesh::viewer
