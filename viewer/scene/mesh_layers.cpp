// The mesh stage's layers (mesh_layers.hpp).
#include "scene/mesh_layers.hpp"

#include <algorithm>
#include <cmath>

#include "scene/tessellate.hpp"

namespace matmesh::viewer {

TriangleQuality triangleQuality(Vec2 a, Vec2 b, Vec2 c) {
  // meshQuality of a one-triangle mesh: the core's own angles and radius ratio. The scratch mesh keeps
  // its storage, so a large mesh costs no allocation per triangle.
  thread_local Mesh one = [] {
    Mesh m;
    m.nodes.resize(3);
    m.triangles = {{0, 1, 2}};
    return m;
  }();
  one.nodes[0] = a;
  one.nodes[1] = b;
  one.nodes[2] = c;
  const MeshQuality q = meshQuality(one);
  return {q.min_angle_deg, q.min_radius_ratio};
}

double qualityValue(QualityMeasure m, const TriangleQuality& q) {
  return m == QualityMeasure::MinAngle ? q.min_angle_deg : q.radius_ratio;
}

double bestQuality(QualityMeasure m) { return m == QualityMeasure::MinAngle ? 60.0 : 1.0; }

double qualityFraction(QualityMeasure m, double value) { return value / bestQuality(m); }

const char* qualityName(QualityMeasure m) {
  return m == QualityMeasure::MinAngle ? "min angle" : "radius ratio";
}

namespace {

// The refinement targets' outlines: every MAT element of a targeted loop (or the one element), and boxes.
void buildRefineLayer(Scene& scene, const std::vector<MatDomain>& domains,
                      const std::vector<RefineTarget>& refine, double tolerance) {
  Layer& out =
      scene.rebuild(layer::kRefineTargets, "Mesh", LayerZ::Contours, lineStyle(palette::kRefine, 6.0f));
  for (const RefineTarget& t : refine) {
    if (t.loop < 0) {
      const Box& b = t.box;
      out.lines.push_back({{b.min, {b.max.x, b.min.y}, b.max, {b.min.x, b.max.y}}, true, {}, {}});
      continue;
    }
    for (const MatDomain& d : domains)
      for (const MatElement& e : d.axis.elements)
        if (e.kind != MatElement::Kind::ReflexVertex && e.loop == t.loop &&
            (t.element < 0 || t.element == e.element))
          out.lines.push_back({tessellate(elementGeometry(e), tolerance), false, {}, {}});
  }
}

}  // namespace

MeshSummary buildMeshLayers(Scene& scene, const std::vector<MatDomain>& domains, QualityMeasure measure,
                            const std::vector<RefineTarget>& refine, double tolerance) {
  buildRefineLayer(scene, domains, refine, tolerance);
  Layer& fill = scene.rebuild(layer::kMeshFill, "Mesh", LayerZ::MeshFill, lineStyle(palette::kWhite, 1.0f));
  fill.pickable = true;
  Layer& edges =
      scene.rebuild(layer::kMeshEdges, "Mesh", LayerZ::MeshEdges, lineStyle(palette::kMeshEdges, 1.0f));
  edges.edges_of = layer::kMeshFill;
  fill.cached = edges.cached = true;
  Layer& worst =
      scene.rebuild(layer::kWorstTriangle, "Mesh", LayerZ::Problem, lineStyle(palette::kWorstTriangle, 3.0f));
  worst.pickable = true;
  MeshSummary sum;
  sum.measure = measure;
  sum.min = bestQuality(measure);
  Triangles& t = fill.triangles;
  std::vector<std::pair<double, PickId>> ranked;
  double total = 0.0, area = 0.0;
  for (size_t di = 0; di < domains.size(); ++di) {
    const Mesh& m = domains[di].mesh;
    if (!m.error.empty() || m.triangles.empty()) continue;
    area += meshQuality(m).area;
    const int base = int(t.nodes.size());
    t.nodes.insert(t.nodes.end(), m.nodes.begin(), m.nodes.end());
    sum.nodes += m.nodes.size();
    for (size_t i = 0; i < m.triangles.size(); ++i) {
      const auto& c = m.triangles[i];
      const double v = qualityValue(
          measure, triangleQuality(m.nodes[size_t(c[0])], m.nodes[size_t(c[1])], m.nodes[size_t(c[2])]));
      const double u = qualityFraction(measure, v);
      t.corners.push_back({base + c[0], base + c[1], base + c[2]});
      t.colors.push_back(qualityColor(u));
      t.picks.push_back(PickId::triangle(int(di), int(i)));
      ranked.push_back({v, t.picks.back()});
      sum.min = std::min(sum.min, v);
      sum.max = std::max(sum.max, v);
      total += v;
      ++sum.histogram[size_t(std::clamp(int(u * kHistogramBins), 0, kHistogramBins - 1))];
    }
  }
  sum.triangles = t.corners.size();
  if (sum.triangles == 0) {
    sum.min = 0.0;
    return sum;
  }
  sum.mean = total / double(sum.triangles);
  sum.typical_size = std::sqrt(area / double(sum.triangles));
  const size_t listed = std::min(ranked.size(), size_t(kWorstListed));
  std::partial_sort(ranked.begin(), ranked.begin() + std::ptrdiff_t(listed), ranked.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t i = 0; i < listed; ++i) {
    const PickId& id = ranked[i].second;
    sum.worst.push_back({id, ranked[i].first});
    const auto corners = findTriangle(domains, id);
    worst.lines.push_back({{(*corners)[0], (*corners)[1], (*corners)[2]}, true, id, {}});
  }
  return sum;
}

float meshEdgeFade(const MeshSummary& summary, double scale) {
  return float(std::clamp((summary.typical_size * scale - 4.0) / 8.0, 0.0, 1.0));
}

std::optional<std::array<Vec2, 3>> findTriangle(const std::vector<MatDomain>& domains, const PickId& id) {
  if (id.kind != PickId::Kind::Triangle || id.region < 0 || size_t(id.region) >= domains.size())
    return std::nullopt;
  const Mesh& m = domains[size_t(id.region)].mesh;
  if (id.index < 0 || size_t(id.index) >= m.triangles.size()) return std::nullopt;
  const auto& c = m.triangles[size_t(id.index)];
  return std::array<Vec2, 3>{m.nodes[size_t(c[0])], m.nodes[size_t(c[1])], m.nodes[size_t(c[2])]};
}

}  // namespace matmesh::viewer
