// The shape stage's layers (shape_layers.hpp).
#include "scene/shape_layers.hpp"

#include <matmesh/approximate.hpp>
#include <string_view>

#include "scene/tessellate.hpp"

namespace matmesh::viewer {
namespace {

const Loop* findLoop(const std::vector<Shape>& regions, int region, int loop) {
  if (region < 0 || region >= int(regions.size())) return nullptr;
  const Shape& s = regions[size_t(region)];
  if (loop == 0) return &s.outer;
  if (loop < 0 || loop > int(s.holes.size())) return nullptr;
  return &s.holes[size_t(loop - 1)];
}

}  // namespace

const Element* findElement(const std::vector<Shape>& regions, const PickId& id) {
  if (id.kind != PickId::Kind::BoundaryElement) return nullptr;
  const Loop* loop = findLoop(regions, id.region, id.loop);
  if (!loop || id.element < 0 || id.element >= int(loop->elements.size())) return nullptr;
  return &loop->elements[size_t(id.element)];
}

void buildShapeLayers(Scene& scene, const std::vector<Shape>& regions, double tolerance,
                      double curve_tolerance) {
  LayerStyle fill_style;
  fill_style.color = palette::kRegionFill;
  Layer& fill = scene.rebuild(layer::kFill, "Shape", LayerZ::Fill, fill_style);
  Layer* by_kind[3] = {
      &scene.rebuild(layer::kLines, "Shape", LayerZ::Boundary, lineStyle(palette::kLines, 2.0f)),
      &scene.rebuild(layer::kArcs, "Shape", LayerZ::Boundary, lineStyle(palette::kArcs, 2.0f)),
      &scene.rebuild(layer::kCurves, "Shape", LayerZ::Boundary, lineStyle(palette::kCurves, 2.0f))};
  Layer& ends = scene.rebuild(layer::kEnds, "Shape", LayerZ::Ends,
                              markerStyle(palette::kElementEnds, MarkerShape::Circle, 5.0f));
  LayerStyle approx_style = lineStyle(palette::kApproximation, 1.5f);
  approx_style.visible = false;
  Layer& approx = scene.rebuild(layer::kApproximation, "Shape", LayerZ::Approximation, approx_style);
  LayerStyle joint_style = markerStyle(palette::kApproximation, MarkerShape::Diamond, 6.0f);
  joint_style.visible = false;
  Layer& joints = scene.rebuild(layer::kApproximationJoints, "Shape", LayerZ::Ends, joint_style);
  for (Layer* l : by_kind) l->pickable = true;

  for (size_t r = 0; r < regions.size(); ++r) {
    const Shape& shape = regions[r];
    const double curve_abs = curve_tolerance * shape.boundingBox().diagonal();
    for (int li = 0; li <= int(shape.holes.size()); ++li) {
      const Loop& loop = *findLoop(regions, int(r), li);
      std::vector<Vec2> ring;
      for (size_t ei = 0; ei < loop.elements.size(); ++ei) {
        const Element& e = loop.elements[ei];
        Polyline pl;
        pl.points = tessellate(e, tolerance);
        pl.pick = PickId::boundaryElement(int(r), li, int(ei));
        ring.insert(ring.end(), pl.points.begin() + (ring.empty() ? 0 : 1), pl.points.end());
        by_kind[size_t(kindOf(e))]->lines.push_back(std::move(pl));
        ends.markers.push_back({startPoint(e), PickId::boundaryElement(int(r), li, int(ei))});
        if (kindOf(e) == ElementKind::Curve) {
          for (const Element& piece : approximateCurve(std::get<Nurbs>(e), curve_abs)) {
            approx.lines.push_back({tessellate(piece, tolerance), false, {}, {}});
            joints.markers.push_back({endPoint(piece), {}});
          }
        }
      }
      fill.fill_rings.push_back(std::move(ring));
    }
  }
}

void buildHighlight(Scene& scene, const char* name, const PickId& id) {
  const bool hover = std::string_view(name) == layer::kHover;
  LayerStyle style;
  style.color = hover ? palette::kHover : palette::kSelection;
  style.line_width_px = hover ? 5.0f : 4.0f;
  style.marker_size_px = 10.0f;
  std::vector<Polyline> lines, outlines;
  std::vector<Marker> markers;
  if (id) {
    for (const Layer& l : scene.layers()) {
      if (!l.pickable) continue;
      for (const Polyline& pl : l.lines)
        if (pl.pick == id) lines.push_back({pl.points, pl.closed, pl.pick, {}});
      for (const Marker& m : l.markers)
        if (m.pick == id) markers.push_back(m);
      for (size_t r = 0; r < l.ring_picks.size() && r < l.fill_rings.size(); ++r)
        if (l.ring_picks[r] == id) outlines.push_back({l.fill_rings[r], true, id, {}});
      const Triangles& t = l.triangles;
      for (size_t i = 0; i < t.picks.size() && i < t.corners.size(); ++i)
        if (t.picks[i] == id)
          outlines.push_back({{t.nodes[size_t(t.corners[i][0])], t.nodes[size_t(t.corners[i][1])],
                               t.nodes[size_t(t.corners[i][2])]},
                              true,
                              id,
                              {}});
    }
  }
  Layer& out = scene.rebuild(name, "Overlay", hover ? LayerZ::Hover : LayerZ::Selection, style);
  for (const Polyline& pl : lines) {
    out.markers.push_back({pl.points.front(), {}});
    out.markers.push_back({pl.points.back(), {}});
  }
  out.markers.insert(out.markers.end(), markers.begin(), markers.end());
  out.lines = std::move(lines);
  out.lines.insert(out.lines.end(), outlines.begin(), outlines.end());
}

}  // namespace matmesh::viewer
