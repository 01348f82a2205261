// The subdomains stage's layers (subdomain_layers.hpp).
#include "scene/subdomain_layers.hpp"

#include <algorithm>
#include <bit>

namespace matmesh::viewer {
namespace {

// Deepest bisection of a curved edge: 2^12 pieces at most.
constexpr int kMaxDepth = 12;

// Appends the points of edge e strictly after u0 up to u1 (either direction), bisecting while the
// chord's midpoint is off the edge by more than the tolerance; curved edges are split at least twice
// so a symmetric arc is not taken for its chord.
void appendEdgePiece(std::vector<Vec2>& out, const MedialAxis& axis, const Decomposition& d,
                     const DecompositionEdge& e, double u0, Vec2 p0, double u1, Vec2 p1, double tolerance,
                     int depth) {
  const double um = 0.5 * (u0 + u1);
  const Vec2 pm = edgePoint(axis, d, e, um);
  const bool split = depth < 2 || distanceToSegment(pm, p0, p1) > tolerance;
  if (split && depth < kMaxDepth) {
    appendEdgePiece(out, axis, d, e, u0, p0, um, pm, tolerance, depth + 1);
    appendEdgePiece(out, axis, d, e, um, pm, u1, p1, tolerance, depth + 1);
    return;
  }
  out.push_back(p1);
}

// Appends edge `index` walked forward (v0 → v1) or backward, its first point skipped when it is the
// last one already there.
void appendEdge(std::vector<Vec2>& out, const MedialAxis& axis, const Decomposition& d, int index,
                bool forward, double tolerance) {
  const DecompositionEdge& e = d.edges[size_t(index)];
  const double u0 = forward ? 0.0 : 1.0, u1 = 1.0 - u0;
  const Vec2 p0 = edgePoint(axis, d, e, u0), p1 = edgePoint(axis, d, e, u1);
  if (out.empty() || out.back() != p0) out.push_back(p0);
  if (e.kind == DecompositionEdge::Kind::Segment)
    out.push_back(p1);
  else
    appendEdgePiece(out, axis, d, e, u0, p0, u1, p1, tolerance, 0);
}

Polyline edgeLine(const MedialAxis& axis, const Decomposition& d, int index, double tolerance) {
  Polyline pl;
  appendEdge(pl.points, axis, d, index, true, tolerance);
  return pl;
}

bool usable(const MatDomain& m) {
  return m.axis.error.empty() && m.decomposition.error.empty() && !m.decomposition.subdomains.empty();
}

}  // namespace

double largestLengthScale(const std::vector<MatDomain>& domains) {
  double largest = 0.0;
  for (const MatDomain& m : domains)
    if (usable(m))
      for (const Subdomain& s : m.decomposition.subdomains) largest = std::max(largest, s.length_scale);
  return largest;
}

std::vector<Vec2> subdomainRing(const MedialAxis& axis, const Decomposition& d, const Subdomain& s,
                                double tolerance) {
  std::vector<Vec2> ring;
  for (const auto& [edge, forward] : subdomainEdges(s)) appendEdge(ring, axis, d, edge, forward, tolerance);
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

void buildSubdomainLayers(Scene& scene, const std::vector<MatDomain>& domains, SubdomainColoring coloring,
                          double tolerance) {
  Layer& fills =
      scene.rebuild(layer::kSubdomains, "Subdomains", LayerZ::Subdomains, lineStyle(palette::kWhite, 1.0f));
  fills.pickable = true;
  Layer& edges = scene.rebuild(layer::kSubdomainEdges, "Subdomains", LayerZ::MatEdges,
                               lineStyle(palette::kSubdomainEdges, 1.0f));
  Layer& ribs =
      scene.rebuild(layer::kRibs, "Subdomains", LayerZ::MaBranches, lineStyle(palette::kRibs, 1.5f));
  Layer& feet = scene.rebuild(layer::kProjections, "Subdomains", LayerZ::BranchPoints,
                              markerStyle(palette::kProjections, MarkerShape::Diamond, 7.0f));
  Layer& marks =
      scene.rebuild(layer::kRuleMarks, "Subdomains", LayerZ::Approximation, lineStyle(palette::kWhite, 2.5f));
  marks.pickable = true;
  const double largest = largestLengthScale(domains);
  for (size_t di = 0; di < domains.size(); ++di) {
    const MatDomain& m = domains[di];
    if (!usable(m)) continue;
    const Decomposition& d = m.decomposition;
    for (size_t i = 0; i < d.subdomains.size(); ++i) {
      const Subdomain& s = d.subdomains[i];
      const PickId id = PickId::subdomain(int(di), int(i));
      std::vector<Vec2> ring = subdomainRing(m.axis, d, s, tolerance);
      if (s.rules != 0) {
        Polyline outline;
        outline.points = ring;
        outline.closed = true;
        outline.pick = id;
        outline.colors.assign(ring.size(), ruleColor(std::countr_zero(s.rules)));
        marks.lines.push_back(std::move(outline));
      }
      fills.fill_rings.push_back(std::move(ring));
      const Color c = coloring == SubdomainColoring::Sides
                          ? (s.sides == 3 ? palette::kThreeSided : palette::kFourSided)
                          : radiusColor(largest > 0 ? s.length_scale / largest : 0.0);
      fills.ring_colors.push_back(coloring == SubdomainColoring::Sides ? c : Color{c.r, c.g, c.b, 0.85f});
      fills.ring_picks.push_back(id);
    }
    for (size_t e = 0; e < d.edges.size(); ++e) {
      const DecompositionEdge& edge = d.edges[e];
      (edge.rib ? ribs : edges).lines.push_back(edgeLine(m.axis, d, int(e), tolerance));
    }
    for (const DecompositionVertex& v : d.vertices)
      if (v.element >= 0 && v.branch_point < 0) feet.markers.push_back({v.position, {}});
  }
}

}  // namespace matmesh::viewer
