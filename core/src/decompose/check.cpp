// Points along decomposition edges and the invariant checker of a decomposition (decompose.hpp): what
// tests, the CLI and the viewer rely on — closed three- and four-sided cycles, consistent sides, and
// subdomains that tile the region (their areas sum to its area).
#include <cmath>
#include <matmesh/decompose.hpp>
#include <sstream>

#include "element_param.hpp"

namespace matmesh {

Vec2 edgePoint(const MedialAxis& axis, const Decomposition& d, const DecompositionEdge& e, double u) {
  if (u <= 0.0) return d.vertices[e.v0].position;
  if (u >= 1.0) return d.vertices[e.v1].position;
  switch (e.kind) {
    case DecompositionEdge::Kind::Boundary:
      return detail::elementPoint(axis.elements[e.element], e.s0 + u * (e.s1 - e.s0));
    case DecompositionEdge::Kind::Branch:
      return axis.branches[e.branch].at(e.s0 + u * (e.s1 - e.s0)) + (1.0 - u) * e.shift0 + u * e.shift1;
    case DecompositionEdge::Kind::Segment:
      break;
  }
  const Vec2 a = d.vertices[e.v0].position, b = d.vertices[e.v1].position;
  return a + u * (b - a);
}

namespace {

using detail::arcIntegral;

// ½∮ p × dp along an edge from v0 to v1: exact for segments, lines and arcs, a fine polyline along
// conics. Each subdomain's area is the sum over its sides with signs; as every interior edge is counted
// once each way, the areas of all subdomains sum to the boundary's integral exactly when they tile it.
double edgeIntegral(const MedialAxis& axis, const Decomposition& d, const DecompositionEdge& e) {
  const Vec2 a = d.vertices[e.v0].position, b = d.vertices[e.v1].position;
  if (e.kind == DecompositionEdge::Kind::Boundary) {
    const MatElement& el = axis.elements[e.element];
    if (el.kind == MatElement::Kind::Arc) return arcIntegral(el, e.s0, e.s1);
  }
  if (e.kind != DecompositionEdge::Kind::Branch || axis.branches[e.branch].curve.kind == MaCurve::Kind::Line)
    return 0.5 * cross(a, b);
  constexpr int n = 256;
  double sum = 0.0;
  Vec2 p = a;
  for (int i = 1; i <= n; ++i) {
    const Vec2 q = edgePoint(axis, d, e, static_cast<double>(i) / n);
    sum += cross(p, q);
    p = q;
  }
  return 0.5 * sum;
}

}  // namespace

double detail::arcIntegral(const MatElement& e, double u0, double u1) {
  const double a0 = std::atan2(e.start.y - e.center.y, e.start.x - e.center.x);
  const double sweep = detail::arcSweep(e);
  const double t0 = a0 + u0 * sweep, t1 = a0 + u1 * sweep;
  const Vec2 c = e.center;
  return 0.5 * (e.radius * e.radius * (t1 - t0) +
                e.radius * (c.x * (std::sin(t1) - std::sin(t0)) - c.y * (std::cos(t1) - std::cos(t0))));
}

double detail::domainArea(const MedialAxis& axis) {
  double a = 0.0;
  for (const auto& e : axis.elements) {
    if (e.kind == MatElement::Kind::Line) a += 0.5 * cross(e.start, e.end);
    if (e.kind == MatElement::Kind::Arc) a += arcIntegral(e, 0.0, 1.0);
  }
  return a;
}

std::vector<std::pair<int, bool>> subdomainEdges(const Subdomain& s) {
  std::vector<std::pair<int, bool>> out;
  for (int e : s.boundary) out.push_back({e, true});
  if (s.rib_b >= 0) out.push_back({s.rib_b, false});
  for (int f : s.far) out.push_back(f >= 0 ? std::pair{f, true} : std::pair{~f, false});
  if (s.rib_a >= 0) out.push_back({s.rib_a, true});
  return out;
}

std::vector<std::string> checkDecomposition(const MedialAxis& axis, const Decomposition& d) {
  std::vector<std::string> problems;
  auto report = [&](auto&&... parts) {
    std::ostringstream os;
    (os << ... << parts);
    problems.push_back(os.str());
  };
  const int nv = static_cast<int>(d.vertices.size()), ne = static_cast<int>(d.edges.size());
  const int ns = static_cast<int>(d.subdomains.size());
  for (int i = 0; i < ne; ++i) {
    const auto& e = d.edges[i];
    if (e.v0 < 0 || e.v0 >= nv || e.v1 < 0 || e.v1 >= nv) report("edge ", i, ": vertex out of range");
    if (e.left >= ns || e.right >= ns) report("edge ", i, ": subdomain out of range");
    if (e.left < 0 && e.right < 0) report("edge ", i, ": no subdomain on either side");
    if (e.kind == DecompositionEdge::Kind::Boundary && e.right >= 0)
      report("edge ", i, ": boundary edge with a subdomain outside");
  }
  if (!problems.empty()) return problems;
  double total = 0.0;
  for (int s = 0; s < ns; ++s) {
    const Subdomain& sd = d.subdomains[s];
    const std::vector<std::pair<int, bool>> sides = subdomainEdges(sd);
    if (sd.sides != 3 && sd.sides != 4) report("subdomain ", s, ": ", sd.sides, " sides");
    double area = 0.0;
    for (size_t k = 0; k < sides.size(); ++k) {
      const auto [edge, forward] = sides[k];
      if (edge < 0 || edge >= ne) {
        report("subdomain ", s, ": edge out of range");
        break;
      }
      const auto& e = d.edges[edge];
      const auto [next, next_forward] = sides[(k + 1) % sides.size()];
      const int head = forward ? e.v1 : e.v0;
      const int tail = next_forward ? d.edges[next].v0 : d.edges[next].v1;
      if (sides.size() > 1 && head != tail) report("subdomain ", s, ": sides do not chain at side ", k);
      if ((forward ? e.left : e.right) != s) report("subdomain ", s, ": edge ", edge, " does not name it");
      area += (forward ? 1.0 : -1.0) * edgeIntegral(axis, d, e);
    }
    if (!(area > 0.0)) report("subdomain ", s, ": area ", area);
    total += area;
  }
  const double expected = detail::domainArea(axis);
  if (std::abs(total - expected) > 1e-6 * std::abs(expected))
    report("subdomain areas sum to ", total, ", the region's area is ", expected);
  return problems;
}

}  // namespace matmesh
