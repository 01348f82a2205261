// The draw mode's layers (draft_layers.hpp).
#include "scene/draft_layers.hpp"

#include "scene/tessellate.hpp"

namespace matmesh::viewer {
namespace {

LayerStyle style(Color c, float width, MarkerShape marker = MarkerShape::Square, float size = 8.0f) {
  LayerStyle s;
  s.color = c;
  s.line_width_px = width;
  s.marker = marker;
  s.marker_size_px = size;
  return s;
}

}  // namespace

void buildDraftLayers(Scene& scene, const Draft& draft, const DraftCheck& check, Handle hovered,
                      std::optional<Vec2> pointer, double tolerance) {
  Layer& edges = scene.rebuild(layer::kDraftEdges, "Draw", LayerZ::Draft, style(palette::kDraft, 2.0f));
  Layer& invalid = scene.rebuild(layer::kDraftInvalid, "Draw", LayerZ::Draft, style(palette::kInvalid, 2.0f));
  Layer& problem = scene.rebuild(layer::kDraftProblem, "Draw", LayerZ::Problem,
                                 style(palette::kInvalid, 5.0f, MarkerShape::Cross, 14.0f));
  Layer& vertices = scene.rebuild(layer::kDraftVertices, "Draw", LayerZ::Draft,
                                  style(palette::kDraft, 2.0f, MarkerShape::Square, 8.0f));
  Layer& handles = scene.rebuild(layer::kDraftHandles, "Draw", LayerZ::Draft,
                                 style(palette::kDraftHandle, 2.0f, MarkerShape::Diamond, 8.0f));
  LayerStyle next_style = style(palette::kDraft, 1.0f);
  next_style.color.a = 0.6f;
  Layer& next = scene.rebuild(layer::kDraftNext, "Draw", LayerZ::Draft, next_style);
  Layer& hover = scene.rebuild(layer::kDraftHover, "Draw", LayerZ::Hover,
                               style(palette::kHover, 2.0f, MarkerShape::Ring, 14.0f));

  const bool bad = !check.problem.empty();
  for (size_t l = 0; l < draft.loops.size(); ++l) {
    const DraftLoop& dl = draft.loops[l];
    Layer& target = bad && dl.closed ? invalid : edges;
    for (size_t i = 0; i < dl.edgeCount(); ++i) {
      Polyline pl{tessellate(dl.edge(i), tolerance), false, {}, {}};
      if (int(l) == check.loop && int(i) == check.edge) {
        problem.lines.push_back(pl);
        problem.markers.push_back({dl.edgeMiddle(i), {}});
      }
      target.lines.push_back(std::move(pl));
      handles.markers.push_back({dl.edgeMiddle(i), {}});
    }
    for (Vec2 p : dl.points) vertices.markers.push_back({p, {}});
    if (!dl.closed && !dl.points.empty() && pointer)
      next.lines.push_back({{dl.points.back(), *pointer}, false, {}, {}});
  }
  if (hovered) {
    const DraftLoop& dl = draft.loops[size_t(hovered.loop)];
    const Vec2 at = hovered.kind == Handle::Kind::Vertex ? dl.points[size_t(hovered.index)]
                                                         : dl.edgeMiddle(size_t(hovered.index));
    hover.markers.push_back({at, {}});
  }
}

void clearDraftLayers(Scene& scene) {
  for (const char* name :
       {layer::kDraftEdges, layer::kDraftInvalid, layer::kDraftProblem, layer::kDraftVertices,
        layer::kDraftHandles, layer::kDraftNext, layer::kDraftHover})
    scene.clear(name);
}

}  // namespace matmesh::viewer
