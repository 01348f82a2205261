// The fine mesh from the decomposition (Gursoy & Patrikalakis 1992, 4.2.3 and 4.2.4; Algorithm 3's
// second half): nodes along every rib and far side at the graded spacing (spacing.cpp), shared by the
// subdomains on both sides so the mesh is conforming; in each subdomain the far side's nodes mapped onto
// the boundary element (the discrete dual of the MAT), which cuts it into quadrilateral strips whose
// two "vertical" edges are normal to the element; node counts on those edges by equation (11),
// interpolating between the subdomain's two ribs; each strip triangulated by cutting off, one at a time,
// the triangle at its corner of largest angle. A three-sided subdomain's degenerate strip (a rib of
// length zero) becomes a fan of triangles at that corner; at a reflex vertex all strips share their
// bottom node, in a sector of a convex arc their top node. Then smoothing (smooth.cpp) and refinement
// (refine.cpp). Linear in the number of triangles: every node is placed by its own strip, no search.
#include <matmesh/mesh.hpp>

#include "../decompose/element_param.hpp"
#include "mesh_internal.hpp"

#include <algorithm>
#include <cmath>

namespace matmesh {

namespace {

using detail::NodeFreedom;
using detail::Slide;

// Fractions in [0, 1] of the n + 1 nodes of n segments along a length over which the spacing goes
// linearly from h0 to h1 (equal increments of ∫ ds / h).
std::vector<double> gradedFractions(int n, double h0, double h1) {
  std::vector<double> f(n + 1);
  const double ratio = h1 / h0;
  for (int i = 0; i <= n; ++i) {
    const double xi = static_cast<double>(i) / n;
    f[i] = std::abs(ratio - 1.0) < 1e-6 ? xi : (std::pow(ratio, xi) - 1.0) / (ratio - 1.0);
  }
  f[0] = 0.0;
  f[n] = 1.0;
  return f;
}

// Segments over `length` at a spacing going linearly from h0 to h1: ∫ ds / h, rounded, at least one.
int segmentCount(double length, double h0, double h1) {
  const double integral = std::abs(h1 - h0) < 1e-9 * h0 ? length / h0
                                                         : length * std::log(h1 / h0) / (h1 - h0);
  return std::max(1, static_cast<int>(std::lround(integral)));
}

double maxAngleOf(const Mesh& m, int a, int b, int c) {
  return detail::maxAngle(m.nodes[a], m.nodes[b], m.nodes[c]);
}

class StripMesher {
 public:
  StripMesher(const MedialAxis& axis, const Decomposition& d, const MeshParams& params)
      : axis_(axis), d_(d), params_(params), h_(detail::vertexSpacing(d, params)) {
    vertex_node_.assign(d.vertices.size(), -1);
    edge_nodes_.resize(d.edges.size());
  }

  Mesh run() {
    for (int s = 0; s < static_cast<int>(d_.subdomains.size()); ++s) meshSubdomain(s);
    detail::improveMesh(mesh_, motion_, params_.smooth,
                        [this](int edge, double u) { return edgePoint(axis_, d_, d_.edges[edge], u); });
    if (!params_.refine.empty()) detail::refineMesh(axis_, mesh_, motion_, params_.refine);
    return std::move(mesh_);
  }

 private:
  const MedialAxis& axis_;
  const Decomposition& d_;
  const MeshParams& params_;
  std::vector<double> h_;  // spacing per decomposition vertex
  Mesh mesh_;
  detail::NodeMotion motion_;
  std::vector<int> vertex_node_;
  // Nodes of a rib or far side from v0 to v1, with the spacing at each.
  struct EdgeNodes {
    std::vector<int> nodes;
    std::vector<double> spacing;
  };
  std::vector<EdgeNodes> edge_nodes_;

  int addNode(Vec2 p, NodeFreedom f, Slide slide = {}) {
    mesh_.nodes.push_back(p);
    motion_.add(f, slide);
    return static_cast<int>(mesh_.nodes.size()) - 1;
  }

  int vertexNode(int v) {
    if (vertex_node_[v] < 0) vertex_node_[v] = addNode(d_.vertices[v].position, NodeFreedom::Fixed);
    return vertex_node_[v];
  }

  // Nodes along an edge at the graded spacing between its end vertices' (by arc length).
  EdgeNodes spacedNodes(int edge) {
    const DecompositionEdge& e = d_.edges[edge];
    const bool curved = e.kind != DecompositionEdge::Kind::Segment &&
                        !(e.kind == DecompositionEdge::Kind::Branch &&
                          axis_.branches[e.branch].curve.kind == MaCurve::Kind::Line) &&
                        !(e.kind == DecompositionEdge::Kind::Boundary &&
                          axis_.elements[e.element].kind == MatElement::Kind::Line);
    const int samples = curved ? 64 : 1;
    std::vector<double> length(samples + 1, 0.0);
    Vec2 p = d_.vertices[e.v0].position;
    for (int k = 1; k <= samples; ++k) {
      const Vec2 q = edgePoint(axis_, d_, e, static_cast<double>(k) / samples);
      length[k] = length[k - 1] + distance(p, q);
      p = q;
    }
    const double h0 = h_[e.v0], h1 = h_[e.v1];
    const int n = segmentCount(length.back(), h0, h1);
    const std::vector<double> f = gradedFractions(n, h0, h1);
    EdgeNodes out;
    out.nodes.push_back(vertexNode(e.v0));
    out.spacing.push_back(h0);
    for (int i = 1; i < n; ++i) {
      const double target = f[i] * length.back();
      const size_t k = std::upper_bound(length.begin(), length.end(), target) - length.begin();
      const size_t k0 = std::min(std::max<size_t>(k, 1), length.size() - 1) - 1;
      const double span = length[k0 + 1] - length[k0];
      const double u = (k0 + (span > 0 ? (target - length[k0]) / span : 0.0)) / samples;
      out.nodes.push_back(addNode(edgePoint(axis_, d_, e, u), NodeFreedom::Slide, {edge, u}));
      out.spacing.push_back(h0 + f[i] * (h1 - h0));
    }
    out.nodes.push_back(vertexNode(e.v1));
    out.spacing.push_back(h1);
    for (size_t i = 1; i + 1 < out.nodes.size(); ++i) {
      motion_.slide[out.nodes[i]].prev = out.nodes[i - 1];
      motion_.slide[out.nodes[i]].next = out.nodes[i + 1];
    }
    return out;
  }

  const EdgeNodes& edgeNodes(int edge) {
    if (edge_nodes_[edge].nodes.empty()) edge_nodes_[edge] = spacedNodes(edge);
    return edge_nodes_[edge];
  }

  // A column of the strips: nodes from the bottom (on the element) to the top (on the far side).
  using Column = std::vector<int>;

  // A rib as a column, bottom (its foot, v1) to top; a missing rib is the single node `corner`.
  Column ribColumn(int rib, int corner_vertex) {
    if (rib < 0) return {vertexNode(corner_vertex)};
    Column c = edgeNodes(rib).nodes;
    std::reverse(c.begin(), c.end());
    return c;
  }

  double ribSpacing(int rib, bool top) {
    const EdgeNodes& e = edgeNodes(rib);
    return top ? e.spacing.front() : e.spacing.back();
  }

  void triangle(int a, int b, int c, int subdomain) {
    mesh_.triangles.push_back({a, b, c});
    mesh_.triangle_subdomain.push_back(subdomain);
    mesh_.triangle_element.push_back(d_.subdomains[subdomain].element);
  }

  // Triangulates the strip between columns l (nearer foot a) and r: triangles cut off one at a time
  // at the corner of largest angle, i.e. choosing the diagonal whose triangle has the smaller largest
  // angle (4.2.4, Fig. 17). Columns may share their bottom (reflex vertex) or top (arc centre) node.
  void strip(const Column& l, const Column& r, int subdomain) {
    const bool shared_bottom = l.front() == r.front(), shared_top = l.back() == r.back();
    size_t i = 0, j = 0;
    if (shared_bottom) {
      triangle(l[0], r[1], l[1], subdomain);
      i = j = 1;
    }
    const size_t p = l.size() - 1 - (shared_top ? 1 : 0), q = r.size() - 1 - (shared_top ? 1 : 0);
    while (i < p || j < q) {
      bool right = i == p;
      if (i < p && j < q) {
        const double up_r = maxAngleOf(mesh_, l[i], r[j], r[j + 1]);
        const double up_l = maxAngleOf(mesh_, l[i], r[j], l[i + 1]);
        right = up_r < up_l;
      }
      if (right) {
        triangle(l[i], r[j], r[j + 1], subdomain);
        ++j;
      } else {
        triangle(l[i], r[j], l[i + 1], subdomain);
        ++i;
      }
    }
    if (shared_top && !(shared_bottom && p == 0 && q == 0)) triangle(l[p], r[q], l.back(), subdomain);
  }

  // Interior column from `bottom` to `top` with `count` nodes graded from spacing hb to ht.
  Column column(int bottom, int top, int count, double hb, double ht) {
    Column c{bottom};
    const Vec2 a = mesh_.nodes[bottom], b = mesh_.nodes[top];
    const std::vector<double> f = gradedFractions(count - 1, hb, ht);
    for (int k = 1; k + 1 < count; ++k) c.push_back(addNode(a + f[k] * (b - a), NodeFreedom::Free));
    c.push_back(top);
    return c;
  }

  // Node counts of the interior columns by equation (11): N_i = k + ⌈i (l − k) / n⌉ between the end
  // columns' k and l nodes (mirrored when l < k, so the rule is the same from either end).
  static int equation11(int i, int n, int k, int l) {
    if (l >= k) return k + static_cast<int>(std::ceil(static_cast<double>(i) * (l - k) / n - 1e-9));
    return l + static_cast<int>(std::ceil(static_cast<double>(n - i) * (k - l) / n - 1e-9));
  }

  // The feet of the far side's nodes (tops[1..n-1]) on the element as parameters, increasing from
  // the a side: by projection (the discrete dual) where it is in order, else by length along the far
  // side (an approximate axis from a processing rule need not project in order).
  std::vector<double> footParams(const MatElement& el, const DecompositionEdge& boundary,
                                 const std::vector<int>& tops) {
    const int n = static_cast<int>(tops.size()) - 1;
    std::vector<double> u(n + 1);
    u[0] = boundary.s0;
    u[n] = boundary.s1;
    bool monotone = true;
    for (int i = 1; i < n; ++i) {
      u[i] = detail::footParam(el, mesh_.nodes[tops[i]]);
      if (!(u[i] > u[i - 1])) monotone = false;
    }
    if (n > 0 && !(u[n] > u[n - 1])) monotone = false;
    if (!monotone) {
      std::vector<double> len(n + 1, 0.0);
      for (int i = 1; i <= n; ++i) len[i] = len[i - 1] + distance(mesh_.nodes[tops[i - 1]], mesh_.nodes[tops[i]]);
      for (int i = 1; i < n; ++i) u[i] = boundary.s0 + (boundary.s1 - boundary.s0) * len[i] / len[n];
    }
    return u;
  }

  // A column to be: its bottom and top nodes and the spacing at each.
  struct ColumnEnds {
    int bottom, top;
    double hb, ht;
  };

  void meshSubdomain(int s) {
    const Subdomain& sd = d_.subdomains[s];
    const MatElement& el = axis_.elements[sd.element];
    const bool reflex = el.kind == MatElement::Kind::ReflexVertex;
    const DecompositionEdge* boundary = sd.boundary >= 0 ? &d_.edges[sd.boundary] : nullptr;
    const int va = boundary ? boundary->v0 : d_.edges[sd.rib_a].v1;
    const int vb = boundary ? boundary->v1 : va;
    const int top_a = sd.rib_a >= 0 ? d_.edges[sd.rib_a].v0 : va;

    // Tops of the columns from the a side to the b side, with their spacing; a sector's far side is
    // its apex, the top of every column.
    std::vector<int> tops;
    std::vector<double> top_spacing;
    if (sd.far.empty()) {
      tops = {vertexNode(top_a), vertexNode(top_a)};
      top_spacing = {h_[top_a], h_[top_a]};
    }
    for (auto it = sd.far.rbegin(); it != sd.far.rend(); ++it) {
      // The far side runs top_b → top_a; read it top_a → top_b.
      const bool forward = *it >= 0;
      const EdgeNodes& en = edgeNodes(forward ? *it : ~*it);
      const size_t count = en.nodes.size();
      for (size_t k = tops.empty() ? 0 : 1; k < count; ++k) {
        const size_t at = forward ? count - 1 - k : k;
        tops.push_back(en.nodes[at]);
        top_spacing.push_back(en.spacing[at]);
      }
    }

    const Column first = ribColumn(sd.rib_a, va), last = ribColumn(sd.rib_b, vb);
    std::vector<ColumnEnds> inner;  // the interior columns, a side to b side
    const int n = static_cast<int>(tops.size()) - 1;
    if (reflex) {
      for (int i = 1; i < n; ++i) inner.push_back({vertexNode(va), tops[i], h_[va], top_spacing[i]});
    } else {
      const std::vector<double> u = footParams(el, *boundary, tops);
      const double ha = h_[va], hb = h_[vb];
      auto spacingAt = [&](double x) {
        const double w = boundary->s1 == boundary->s0 ? 0.0 : (x - boundary->s0) / (boundary->s1 - boundary->s0);
        return ha + w * (hb - ha);
      };
      double last_u = u[0];
      for (int i = 0; i < n; ++i) {
        if (i > 0) {
          // Where the feet crowd (a concave arc, the far side farther from its centre), columns share
          // their foot: a fan up to the far side instead of slivers (never a rib of length zero's foot:
          // its column is a single node).
          const int previous = inner.empty() ? (sd.rib_a >= 0 ? first.front() : -1) : inner.back().bottom;
          const double previous_u = inner.empty() ? u[0] : last_u;
          const bool crowded = detail::elementLength(el, previous_u, u[i]) < 0.5 * spacingAt(u[i]);
          if (crowded && previous >= 0) {
            inner.push_back({previous, tops[i], spacingAt(previous_u), top_spacing[i]});
          } else {
            inner.push_back({addNode(detail::elementPoint(el, u[i]), NodeFreedom::Fixed), tops[i],
                             spacingAt(u[i]), top_spacing[i]});
            last_u = u[i];
          }
        }
        // Where the element is longer than the far side between two feet (a convex arc, the far side
        // nearer its centre), more boundary nodes, in a fan of columns up to the nearer top (never up
        // to a corner where a rib has length zero: its column is a single node).
        const double gap = detail::elementLength(el, u[i], u[i + 1]);
        const double h = spacingAt(0.5 * (u[i] + u[i + 1]));
        const int pieces = std::max(1, static_cast<int>(std::lround(gap / h)));
        for (int k = 1; k < pieces; ++k) {
          const double x = u[i] + (u[i + 1] - u[i]) * k / pieces;
          bool to_next = 2 * k > pieces;
          if (i == 0 && sd.rib_a < 0) to_next = true;
          if (i + 1 == n && sd.rib_b < 0) to_next = false;
          const int top = to_next ? i + 1 : i;
          inner.push_back({addNode(detail::elementPoint(el, x), NodeFreedom::Fixed), tops[top], spacingAt(x),
                           top_spacing[top]});
          last_u = x;
        }
      }
    }
    std::vector<Column> columns{first};
    const int m = static_cast<int>(inner.size()) + 1;
    const int k = static_cast<int>(first.size()), l = static_cast<int>(last.size());
    for (int i = 1; i < m; ++i) {
      const ColumnEnds& c = inner[i - 1];
      columns.push_back(column(c.bottom, c.top, std::max(2, equation11(i, m, k, l)), c.hb, c.ht));
    }
    columns.push_back(last);
    for (size_t c = 0; c + 1 < columns.size(); ++c) strip(columns[c], columns[c + 1], s);
    if (!reflex && !sd.far.empty()) {
      // The feet slide along the boundary between their neighbours (a sector's own boundary nodes
      // already do).
      std::vector<int> feet;
      for (const Column& c : columns)
        if (feet.empty() || feet.back() != c.front()) feet.push_back(c.front());
      const double s0 = boundary->s0, span = boundary->s1 - boundary->s0;
      for (size_t k = 1; k + 1 < feet.size(); ++k) {
        const double u = span != 0 ? (detail::footParam(el, mesh_.nodes[feet[k]]) - s0) / span : 0.5;
        motion_.freedom[feet[k]] = NodeFreedom::Slide;
        motion_.slide[feet[k]] = {sd.boundary, u, feet[k - 1], feet[k + 1]};
      }
    }
    if (!reflex) {
      for (size_t c = 0; c + 1 < columns.size(); ++c) {
        const int a = columns[c].front(), b = columns[c + 1].front();
        if (a != b) mesh_.boundary.push_back({a, b, el.loop, el.element});
      }
    }
  }
};

}  // namespace

Mesh meshDecomposition(const MedialAxis& axis, const Decomposition& d, const MeshParams& params) {
  if (!d.error.empty()) {
    Mesh m;
    m.error = "decomposition has an error: " + d.error;
    return m;
  }
  return StripMesher(axis, d, params).run();
}

}  // namespace matmesh
