// The mat stage's layers (mat_layers.hpp).
#include "scene/mat_layers.hpp"

#include <matmesh/mat_sample.hpp>

#include "scene/tessellate.hpp"

namespace matmesh::viewer {

const char* branchPointLayer(BranchPoint::Kind k) {
  switch (k) {
    case BranchPoint::Kind::Initial:
      return layer::kInitialPoints;
    case BranchPoint::Kind::Intermediate:
      return layer::kIntermediatePoints;
    case BranchPoint::Kind::Final:
      return layer::kFinalPoints;
    default:
      return nullptr;
  }
}

void buildMatLayers(Scene& scene, const std::vector<MatDomain>& domains, double tolerance) {
  Layer& edges = scene.rebuild(layer::kVoronoiEdges, "Medial axis", LayerZ::MatEdges,
                               lineStyle(palette::kVoronoiEdges, 1.0f));
  // White: the per-point radius colours show as they are.
  Layer& branches =
      scene.rebuild(layer::kMaBranches, "Medial axis", LayerZ::MaBranches, lineStyle(palette::kWhite, 2.5f));
  scene.rebuild(layer::kInitialPoints, "Medial axis", LayerZ::BranchPoints,
                markerStyle(palette::kInitial, MarkerShape::Diamond, 11.0f));
  scene.rebuild(layer::kIntermediatePoints, "Medial axis", LayerZ::BranchPoints,
                markerStyle(palette::kIntermediate, MarkerShape::Square, 9.0f));
  scene.rebuild(layer::kFinalPoints, "Medial axis", LayerZ::BranchPoints,
                markerStyle(palette::kFinal, MarkerShape::Circle, 10.0f));
  edges.pickable = branches.pickable = true;
  const double largest = largestRadius(domains);
  for (size_t d = 0; d < domains.size(); ++d) {
    const MedialAxis& m = domains[d].axis;
    if (!m.error.empty()) continue;
    for (size_t b = 0; b < m.branches.size(); ++b) {
      Polyline pl;
      pl.pick = PickId::branch(int(d), int(b));
      const bool ma = !m.branches[b].voronoi_edge;
      for (const glm::dvec3& s : sampleBranch(m, int(b), tolerance)) {
        pl.points.push_back({s.x, s.y});
        if (ma) pl.colors.push_back(radiusColor(largest > 0 ? s.z / largest : 0.0));
      }
      (ma ? branches : edges).lines.push_back(std::move(pl));
    }
    for (size_t p = 0; p < m.branch_points.size(); ++p) {
      const BranchPoint& bp = m.branch_points[p];
      if (const char* name = branchPointLayer(bp.kind)) {
        Layer& l = *scene.find(name);
        l.pickable = true;
        l.markers.push_back({bp.position, PickId::branchPoint(int(d), int(p))});
      }
    }
  }
}

std::optional<Disc> discAt(const std::vector<MatDomain>& domains, const PickId& id, Vec2 pointer,
                           double tolerance) {
  if (const BranchPoint* p = findBranchPoint(domains, id)) return Disc{p->position, p->h};
  if (!findBranch(domains, id)) return std::nullopt;
  const auto samples = sampleBranch(domains[size_t(id.region)].axis, id.index, tolerance);
  std::optional<Disc> best;
  double best_d = 0.0;
  for (size_t i = 0; i + 1 < samples.size(); ++i) {
    const Vec2 a{samples[i].x, samples[i].y}, b{samples[i + 1].x, samples[i + 1].y};
    const Vec2 q = closestOnSegment(pointer, a, b);
    const double len = distance(a, b), t = len > 0 ? distance(a, q) / len : 0.0;
    if (!best || distance(pointer, q) < best_d) {
      best = Disc{q, samples[i].z + t * (samples[i + 1].z - samples[i].z)};
      best_d = distance(pointer, q);
    }
  }
  if (!best && !samples.empty()) best = Disc{{samples[0].x, samples[0].y}, samples[0].z};
  return best;
}

void buildDiscLayer(Scene& scene, const std::optional<Disc>& disc, double tolerance) {
  LayerStyle style = lineStyle(palette::kDisc, 1.5f);
  style.marker = MarkerShape::Cross;
  style.marker_size_px = 10.0f;
  Layer& out = scene.rebuild(layer::kDisc, "Medial axis", LayerZ::Disc, style);
  if (!disc || !(disc->radius > 0)) return;
  out.lines.push_back({tessellate(Arc::circle(disc->center, disc->radius), tolerance), false, {}, {}});
  out.markers.push_back({disc->center, {}});
}

}  // namespace matmesh::viewer
