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
#include <algorithm>
#include <cmath>
#include <limits>
#include <matmesh/mesh.hpp>
#include <unordered_map>

#include "../decompose/element_param.hpp"
#include "mesh_internal.hpp"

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
  const double integral =
      std::abs(h1 - h0) < 1e-9 * h0 ? length / h0 : length * std::log(h1 / h0) / (h1 - h0);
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
    if (unused_) dropUnusedNodes();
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
  std::vector<char> is_foot_;  // per node, grown as feet are made
  bool unused_ = false;        // some nodes are in no triangle (clipSubdomain, a column left out)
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

  // A foot made by a subdomain for one of its columns (not a decomposition vertex): it may slide.
  int addFoot(Vec2 p) {
    const int node = addNode(p, NodeFreedom::Fixed);
    is_foot_.resize(mesh_.nodes.size(), 0);
    is_foot_[node] = 1;
    return node;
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

  // Whether nodes a, b, c turn counter-clockwise, strictly (the exact predicate).
  bool ccw(int a, int b, int c) const { return orient(mesh_.nodes[a], mesh_.nodes[b], mesh_.nodes[c]) > 0; }

  void triangle(int a, int b, int c, int subdomain, int element) {
    mesh_.triangles.push_back({a, b, c});
    mesh_.triangle_subdomain.push_back(subdomain);
    mesh_.triangle_element.push_back(element);
  }

  // Triangulates the strip between columns l (nearer foot a) and r: triangles cut off one at a time
  // at the corner of largest angle, i.e. choosing the diagonal whose triangle has the smaller largest
  // angle (4.2.4, Fig. 17). Columns may share their bottom (reflex vertex) or top (arc centre) node.
  void strip(const Column& l, const Column& r, int subdomain, int element) {
    const bool shared_bottom = l.front() == r.front(), shared_top = l.back() == r.back();
    // Columns that meet at both ends, or a single node on a column that starts or ends there, bound
    // nothing: no triangle (were a strip lost so, the mesh's own check would say so).
    if ((shared_bottom && shared_top) || ((shared_bottom || shared_top) && (l.size() < 2 || r.size() < 2)))
      return;
    size_t i = 0, j = 0;
    if (shared_bottom) {
      triangle(l[0], r[1], l[1], subdomain, element);
      i = j = 1;
    }
    const size_t p = l.size() - 1 - (shared_top ? 1 : 0), q = r.size() - 1 - (shared_top ? 1 : 0);
    while (i < p || j < q) {
      bool right = i == p;
      if (i < p && j < q) {
        // Of the two, never an inverted one when the other is not (a strip bent by a curved far side).
        const bool ok_r = ccw(l[i], r[j], r[j + 1]), ok_l = ccw(l[i], r[j], l[i + 1]);
        const double up_r = maxAngleOf(mesh_, l[i], r[j], r[j + 1]);
        const double up_l = maxAngleOf(mesh_, l[i], r[j], l[i + 1]);
        right = ok_r != ok_l ? ok_r : up_r < up_l;
      }
      if (right) {
        triangle(l[i], r[j], r[j + 1], subdomain, element);
        ++j;
      } else {
        triangle(l[i], r[j], l[i + 1], subdomain, element);
        ++i;
      }
    }
    if (shared_top) triangle(l[p], r[q], l.back(), subdomain, element);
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

  // A subdomain's boundary as a chain of edges, by length s from foot a (0) to foot b (total).
  struct BoundaryChain {
    std::vector<int> edges;
    std::vector<double> start;  // s where each edge starts, then the total
    double total() const { return start.back(); }
    // The edge holding s (the first of two at a joint).
    size_t edgeAt(double s) const {
      const size_t j = std::upper_bound(start.begin(), start.end() - 1, s) - start.begin();
      return std::min(j == 0 ? 0 : j - 1, edges.size() - 1);
    }
  };

  // The bottom node at s on the chain: a foot made there, or the vertex at a joint or end within the
  // tolerance (a foot on top of a vertex would be a second node at one place).
  int footAt(const BoundaryChain& c, double s) {
    for (size_t j = 0; j <= c.edges.size(); ++j) {
      if (std::abs(s - c.start[j]) > d_.tolerance) continue;
      const DecompositionEdge& e = d_.edges[c.edges[std::min(j, c.edges.size() - 1)]];
      return vertexNode(j < c.edges.size() ? e.v0 : e.v1);
    }
    return addFoot(chainPoint(c, s));
  }

  BoundaryChain boundaryChain(const Subdomain& sd) const {
    BoundaryChain c;
    c.start.push_back(0.0);
    for (int b : sd.boundary) {
      const DecompositionEdge& e = d_.edges[b];
      c.edges.push_back(b);
      c.start.push_back(c.start.back() + detail::elementLength(axis_.elements[e.element], e.s0, e.s1));
    }
    return c;
  }

  // Local parameter (0..1 from v0 to v1) of the foot of p on boundary edge `edge`, and the distance.
  std::pair<double, double> footOnEdge(int edge, Vec2 p) const {
    const DecompositionEdge& e = d_.edges[edge];
    const MatElement& el = axis_.elements[e.element];
    const double span = e.s1 - e.s0;
    const double u = std::clamp(detail::footParam(el, p), std::min(e.s0, e.s1), std::max(e.s0, e.s1));
    return {span != 0 ? (u - e.s0) / span : 0.0, distance(p, detail::elementPoint(el, u))};
  }

  // The point at s on the chain, the edge it is on and its local parameter there.
  Vec2 chainPoint(const BoundaryChain& c, double s, size_t* edge = nullptr, double* local = nullptr) const {
    const size_t j = c.edgeAt(s);
    const double len = c.start[j + 1] - c.start[j];
    const double u = len > 0 ? std::clamp((s - c.start[j]) / len, 0.0, 1.0) : 0.0;
    if (edge) *edge = j;
    if (local) *local = u;
    return edgePoint(axis_, d_, d_.edges[c.edges[j]], u);
  }

  double chainSpacing(const BoundaryChain& c, double s) const {
    const size_t j = c.edgeAt(s);
    const DecompositionEdge& e = d_.edges[c.edges[j]];
    const double len = c.start[j + 1] - c.start[j];
    const double u = len > 0 ? std::clamp((s - c.start[j]) / len, 0.0, 1.0) : 0.0;
    return h_[e.v0] + u * (h_[e.v1] - h_[e.v0]);
  }

  // The longest stretch of an arc between two boundary nodes: a quarter turn. A small round hole far
  // from everything has a spacing longer than its half circle; two subdomains of one segment each
  // would mesh it as a polygon of two sides, which bounds nothing.
  double arcStep(const BoundaryChain& c, double s) const {
    const MatElement& el = axis_.elements[d_.edges[c.edges[c.edgeAt(s)]].element];
    return el.kind == MatElement::Kind::Arc ? 0.5 * kPi * el.radius : std::numeric_limits<double>::infinity();
  }

  // A column to be: where its bottom is along the boundary, its bottom node (-1: to be made at s), its
  // top node and the index of that top along the far side, and the spacing at both ends.
  struct ColumnEnds {
    double s;
    int bottom, top, top_index;
    double hb, ht;
    bool joint = false;  // its bottom is a joint of the chain: a boundary node whatever its neighbours
  };

  // The interior columns of a subdomain with a boundary, from the a side to the b side: one up to each
  // node of the far side from its foot (the discrete dual), those kept from ribs that rules removed,
  // one at each joint of the chain, and fans where the boundary is longer than the far side between two
  // feet (a convex arc) or where feet crowd (a concave one: they share their bottom).
  std::vector<ColumnEnds> interiorColumns(const Subdomain& sd, const BoundaryChain& c,
                                          const std::vector<int>& tops, const std::vector<int>& top_branch,
                                          const std::vector<double>& top_spacing) {
    const int n = static_cast<int>(tops.size()) - 1;
    // Where the chain's vertices are (s), and which of its edges lie on each element: a foot is found on
    // the elements of the branch it comes from, never by a search along the whole chain.
    std::unordered_map<int, double> vertex_s;
    std::unordered_map<int, std::vector<size_t>> on_element;
    for (size_t j = 0; j < c.edges.size(); ++j) {
      const DecompositionEdge& e = d_.edges[c.edges[j]];
      vertex_s.emplace(e.v0, c.start[j]);
      vertex_s[e.v1] = c.start[j + 1];
      on_element[e.element].push_back(j);
    }
    auto sOnEdge = [&](size_t j, Vec2 p) {
      return c.start[j] + footOnEdge(c.edges[j], p).first * (c.start[j + 1] - c.start[j]);
    };
    // The foot of a node of a branch between elements: on whichever of them the chain has (the nearer,
    // among those not behind `after`); a reflex vertex is its own foot.
    auto footOf = [&](int node, int branch, double after) {
      const Vec2 p = mesh_.nodes[node];
      double best_s = -1.0, best_d = 0.0;
      if (branch < 0) return best_s;
      const MaBranch& b = axis_.branches[branch];
      for (int el : {b.element_a, b.element_b}) {
        const MatElement& e = axis_.elements[el];
        std::vector<double> candidates;
        if (e.kind == MatElement::Kind::ReflexVertex) {
          for (const auto& [v, vs] : vertex_s)
            if (distance(d_.vertices[v].position, e.center) <= d_.tolerance) candidates.push_back(vs);
        } else if (auto it = on_element.find(el); it != on_element.end()) {
          for (size_t j : it->second) candidates.push_back(sOnEdge(j, p));
        }
        for (double cs : candidates) {
          const double dist = distance(p, chainPoint(c, cs));
          const bool ahead = cs >= after, best_ahead = best_s >= after;
          if (best_s < 0 || (ahead && !best_ahead) || (ahead == best_ahead && dist < best_d)) {
            best_s = cs;
            best_d = dist;
          }
        }
      }
      return best_s;
    };
    std::unordered_map<int, std::vector<int>> kept;  // top node -> bottom vertices of kept ribs
    for (const auto& [top, bottom] : sd.inner) kept[vertexNode(top)].push_back(bottom);
    std::vector<ColumnEnds> out;
    std::vector<char> fixed;
    double last_s = 0.0;
    for (int i = 0; i <= n; ++i) {
      // (A sector's far side is its apex twice: its kept ribs once.)
      auto it = i > 0 && tops[i] == tops[i - 1] ? kept.end() : kept.find(tops[i]);
      if (it != kept.end()) {
        const auto from = static_cast<long>(out.size());
        for (int bottom : it->second) {
          double bs = -1.0;
          if (auto v = vertex_s.find(bottom); v != vertex_s.end()) {
            bs = v->second;
          } else if (auto e = on_element.find(d_.vertices[bottom].element); e != on_element.end()) {
            for (size_t j : e->second) {
              const auto [local, dist] = footOnEdge(c.edges[j], d_.vertices[bottom].position);
              if (dist <= 1e3 * d_.tolerance) bs = c.start[j] + local * (c.start[j + 1] - c.start[j]);
            }
          }
          if (bs < 0) continue;  // not on this chain: cannot be (a rule keeps the ribs it removes)
          out.push_back({bs, vertexNode(bottom), tops[i], i, 0.0, top_spacing[i]});
          fixed.push_back(1);
          last_s = std::max(last_s, bs);
        }
        // Ribs a rule kept from one top (merged pieces fanning to it) in the order of their feet, a to b:
        // the rules merge from b to a, and when the projected feet fall out of order the columns keep
        // the order they are pushed in (out of order, two columns would fold or meet at both ends).
        std::stable_sort(out.begin() + from, out.end(),
                         [](const ColumnEnds& x, const ColumnEnds& y) { return x.s < y.s; });
      } else if (i > 0 && i < n) {
        const double fs = footOf(tops[i], top_branch[i], last_s);
        out.push_back({fs < 0 ? last_s : fs, -1, tops[i], i, 0.0, top_spacing[i]});
        fixed.push_back(0);
        last_s = std::max(last_s, out.back().s);
      }
    }
    std::vector<size_t> order(out.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return out[x].s < out[y].s; });
    bool monotone = true;
    for (size_t k = 1; k < order.size(); ++k)
      monotone = monotone && out[order[k]].top_index >= out[order[k - 1]].top_index;
    if (!monotone) {
      // The far side does not project in order (an approximate axis): the projected feet by length
      // along the far side between the fixed ones instead.
      std::vector<double> along(n + 1, 0.0);
      for (int i = 1; i <= n; ++i)
        along[i] = along[i - 1] + distance(mesh_.nodes[tops[i - 1]], mesh_.nodes[tops[i]]);
      double s0 = 0.0, a0 = 0.0;
      for (size_t k = 0; k < out.size(); ++k) {
        if (fixed[k]) {
          s0 = out[k].s;
          a0 = along[out[k].top_index];
          continue;
        }
        size_t next = k + 1;
        while (next < out.size() && !fixed[next]) ++next;
        const double s1 = next < out.size() ? out[next].s : c.total();
        const double a1 = next < out.size() ? along[out[next].top_index] : along[n];
        out[k].s = a1 > a0 ? s0 + (s1 - s0) * (along[out[k].top_index] - a0) / (a1 - a0) : s0;
      }
      for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    }
    std::vector<ColumnEnds> sorted;
    for (size_t k : order) sorted.push_back(out[k]);
    // A column at every joint of the chain, up to the top of the column before it.
    for (size_t j = 1; j < c.edges.size(); ++j) {
      const int joint = vertexNode(d_.edges[c.edges[j]].v0);
      bool present = false;
      for (auto& col : sorted) {
        if (col.bottom != joint) continue;
        col.joint = present = true;  // a kept rib at the joint: its bottom stays
      }
      if (present) continue;
      const double s = c.start[j];
      size_t at = 0;
      while (at < sorted.size() && sorted[at].s <= s) ++at;
      const int top_index = at > 0 ? sorted[at - 1].top_index : 0;
      sorted.insert(sorted.begin() + static_cast<long>(at),
                    {s, joint, tops[top_index], top_index, 0.0, top_spacing[top_index], true});
    }
    // Bottoms: made where the feet do not crowd; fans where the boundary is long.
    std::vector<ColumnEnds> cols;
    last_s = 0.0;
    int last_bottom = sd.rib_a >= 0 ? vertexNode(d_.edges[c.edges.front()].v0) : -1;
    int last_top_index = 0;
    auto fan = [&](double s_from, double s_to, int top_from, int top_to, bool to_corner_from,
                   bool to_corner_to) {
      const double h = std::min(chainSpacing(c, 0.5 * (s_from + s_to)), arcStep(c, 0.5 * (s_from + s_to)));
      const int pieces = std::max(1, static_cast<int>(std::lround((s_to - s_from) / h)));
      for (int k = 1; k < pieces; ++k) {
        const double s = s_from + (s_to - s_from) * k / pieces;
        bool to_next = 2 * k > pieces;
        if (to_corner_from) to_next = true;
        if (to_corner_to) to_next = false;
        const int ti = to_next ? top_to : top_from;
        cols.push_back({s, footAt(c, s), tops[ti], ti, chainSpacing(c, s), top_spacing[ti]});
      }
    };
    for (size_t k = 0; k <= sorted.size(); ++k) {
      const bool end = k == sorted.size();
      ColumnEnds col =
          end ? ColumnEnds{c.total(),     vertexNode(d_.edges[c.edges.back()].v1), tops[n], n, 0.0,
                           top_spacing[n]}
              : sorted[k];
      fan(last_s, col.s, last_top_index, col.top_index, cols.empty() && sd.rib_a < 0 && last_top_index == 0,
          end && sd.rib_b < 0);
      if (end) break;
      // A foot (projected, or a rib's that a rule removed) nearer than half the spacing to the bottom
      // before it, or to the next joint or end, shares that bottom: a fan instead of a sliver.
      if (!col.joint) {
        const double h = 0.5 * chainSpacing(c, col.s);
        double next_s = c.total();
        int next_bottom = sd.rib_b >= 0 ? vertexNode(d_.edges[c.edges.back()].v1) : -1;
        int next_top = tops[n];
        if (k + 1 < sorted.size()) {  // only the column just before a joint may take its bottom
          next_s = sorted[k + 1].s;
          next_bottom = sorted[k + 1].joint ? sorted[k + 1].bottom : -1;
          next_top = sorted[k + 1].top;
        }
        // (Never both ends of a neighbour's: the strip between would be empty.)
        if (next_top == col.top) next_bottom = -1;
        if (last_bottom >= 0 && col.s - last_s < h && tops[last_top_index] != col.top) {
          col.bottom = last_bottom;
          col.s = last_s;
        } else if (next_bottom >= 0 && next_s - col.s < h) {
          col.bottom = next_bottom;
          col.s = next_s;
        } else if (col.bottom < 0) {
          col.bottom = footAt(c, col.s);
        }
      }
      col.hb = chainSpacing(c, col.s);
      cols.push_back(col);
      last_s = col.s;
      last_bottom = col.bottom;
      last_top_index = col.top_index;
    }
    return cols;
  }

  // The columns by where their bottoms are along the boundary (crossing columns fold the strips).
  static std::vector<size_t> alongBoundary(const std::vector<double>& bottom_s) {
    std::vector<size_t> order(bottom_s.size());
    for (size_t c = 0; c < order.size(); ++c) order[c] = c;
    std::stable_sort(order.begin(), order.end(),
                     [&bottom_s](size_t a, size_t b) { return bottom_s[a] < bottom_s[b]; });
    return order;
  }

  // A reflex vertex's fan, ring by ring (a spider's web): ring k holds the k-th nodes of the ribs
  // and of those columns to the far side that are still a spacing apart there, ring 0 the vertex,
  // the last ring the far side. A column dropped from a ring is dropped from those inside it, so the
  // vertex meets only a few columns and no triangle there has the fan's angle over its columns.
  // Neighbouring rings are zipped by the largest-angle rule, as strips are.
  // `first` and `last` run from the vertex out, `tops` (the outermost ring) from first's end to last's,
  // clockwise round the vertex. A convex arc's sector is such a fan too, round the arc's centre.
  void meshFan(int s, int apex, double h_apex, const Column& first, const Column& last,
               const std::vector<int>& tops, const std::vector<double>& top_spacing) {
    const Subdomain& sd = d_.subdomains[s];
    const int m = static_cast<int>(tops.size()) - 1;
    const Vec2 at = mesh_.nodes[apex];
    int rings = static_cast<int>(std::max(first.size(), last.size())) - 1;
    for (int j = 1; j < m; ++j)
      rings = std::max(rings, segmentCount(distance(at, mesh_.nodes[tops[j]]), h_apex, top_spacing[j]));
    std::vector<std::vector<double>> f(m + 1);
    for (int j = 1; j < m; ++j) f[j] = gradedFractions(rings, h_apex, top_spacing[j]);
    auto position = [&](int j, int k) { return at + f[j][k] * (mesh_.nodes[tops[j]] - at); };
    auto ribNode = [&](const Column& c, int k) {
      return c[static_cast<size_t>(std::lround(static_cast<double>(k) * (c.size() - 1) / rings))];
    };
    // Which columns each ring holds, from the far side in.
    std::vector<std::vector<int>> held(rings + 1);
    for (int j = 0; j <= m; ++j) held[rings].push_back(j);
    for (int k = rings - 1; k >= 1; --k) {
      Vec2 previous = mesh_.nodes[ribNode(first, k)];
      const Vec2 end = mesh_.nodes[ribNode(last, k)];
      held[k].push_back(0);
      for (int j : held[k + 1]) {
        if (j == 0 || j == m) continue;
        const Vec2 p = position(j, k);
        const double h = h_apex + f[j][k] * (top_spacing[j] - h_apex);
        if (distance(p, previous) < 0.6 * h || distance(p, end) < 0.6 * h) continue;
        held[k].push_back(j);
        previous = p;
      }
      held[k].push_back(m);
    }
    std::vector<std::vector<int>> ring(rings + 1);
    ring[0] = {apex};
    ring[rings] = tops;
    for (int k = 1; k < rings; ++k) {
      for (int j : held[k]) {
        const int node = j == 0   ? ribNode(first, k)
                         : j == m ? ribNode(last, k)
                                  : addNode(position(j, k), NodeFreedom::Free);
        if (ring[k].empty() || ring[k].back() != node) ring[k].push_back(node);
      }
    }
    for (int k = 0; k < rings; ++k) zipRings(ring[k], ring[k + 1], s, sd.element);
  }

  // Triangulates between ring `in` and the next one out, both from rib a to rib b; they may share
  // their ends (a rib with fewer nodes than rings).
  void zipRings(const std::vector<int>& in, const std::vector<int>& out, int s, int element) {
    if (in.size() == 1) {  // the vertex: a fan to the first ring
      for (size_t j = 0; j + 1 < out.size(); ++j)
        if (out[j] != in[0] && out[j + 1] != in[0]) triangle(in[0], out[j + 1], out[j], s, element);
      return;
    }
    const bool shared_a = in.front() == out.front(), shared_b = in.back() == out.back();
    size_t i = 0, j = 0;
    if (shared_a) {
      if (in.size() < 2 || out.size() < 2) return;
      triangle(in[0], in[1], out[1], s, element);
      i = j = 1;
    }
    const size_t p = in.size() - 1 - (shared_b ? 1 : 0), q = out.size() - 1 - (shared_b ? 1 : 0);
    if (shared_a && shared_b && in.size() == 2) {  // the two rings are one edge and a path round it
      for (size_t k = 1; k + 2 < out.size(); ++k) triangle(in[1], out[k + 1], out[k], s, element);
      return;
    }
    // Rings turn corners (a far side of several branches), where the largest-angle rule can run one
    // ring out ahead of the other: advance the ring whose next node is behind, by the fraction of its
    // length, unless that triangle would invert and the other not.
    auto fractions = [this](const std::vector<int>& r) {
      std::vector<double> t(r.size(), 0.0);
      for (size_t k = 1; k < r.size(); ++k)
        t[k] = t[k - 1] + distance(mesh_.nodes[r[k - 1]], mesh_.nodes[r[k]]);
      for (double& x : t) x /= t.back() > 0 ? t.back() : 1.0;
      return t;
    };
    const std::vector<double> t_in = fractions(in), t_out = fractions(out);
    while (i < p || j < q) {
      bool outward = i == p;
      if (i < p && j < q) {
        const bool ok_out = ccw(in[i], out[j + 1], out[j]), ok_in = ccw(in[i], in[i + 1], out[j]);
        outward = ok_out != ok_in ? ok_out : t_out[j + 1] < t_in[i + 1];
      }
      if (outward) {
        triangle(in[i], out[j + 1], out[j], s, element);
        ++j;
      } else {
        triangle(in[i], in[i + 1], out[j], s, element);
        ++i;
      }
    }
    if (shared_b && i < in.size() - 1 && j < out.size() - 1) triangle(in[i], in.back(), out[j], s, element);
  }

  bool folded(size_t first_triangle) const {
    for (size_t t = first_triangle; t < mesh_.triangles.size(); ++t) {
      const auto& [a, b, c] = mesh_.triangles[t];
      if (!ccw(a, b, c)) return true;
    }
    return false;
  }

  // Replaces the strips of subdomain s (its triangles from first_triangle on) by ear clipping of its
  // boundary polygon: the bottoms of the columns, rib b up, the far side back, rib a down. The
  // columns' interior nodes are left unused (dropped before the improvement passes).
  void clipSubdomain(int s, size_t first_triangle, const std::vector<Column>& columns,
                     const std::vector<double>& bottom_s, const std::vector<int>& tops) {
    std::vector<int> ring;
    auto push = [&ring](int node) {
      if (ring.empty() || ring.back() != node) ring.push_back(node);
    };
    for (size_t c : alongBoundary(bottom_s)) push(columns[c].front());
    for (int node : columns.back()) push(node);
    for (auto it = tops.rbegin(); it != tops.rend(); ++it) push(*it);
    for (auto it = columns.front().rbegin(); it != columns.front().rend(); ++it) push(*it);
    while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
    std::vector<Vec2> polygon;
    for (int node : ring) polygon.push_back(mesh_.nodes[node]);
    const std::vector<std::array<int, 3>> ears = detail::clipEars(polygon);
    if (ears.empty()) return;  // not simple either: the mesh's own check reports the strips
    dropTriangles(first_triangle);
    for (const auto& [a, b, c] : ears) triangle(ring[a], ring[b], ring[c], s, d_.subdomains[s].element);
  }

  // Takes back the triangles from first_triangle on; their free nodes are dropped before improving.
  void dropTriangles(size_t first_triangle) {
    for (size_t t = first_triangle; t < mesh_.triangles.size(); ++t)
      for (int node : mesh_.triangles[t])
        if (motion_.freedom[node] == NodeFreedom::Free) unused_ = true;
    mesh_.triangles.resize(first_triangle);
    mesh_.triangle_subdomain.resize(first_triangle);
    mesh_.triangle_element.resize(first_triangle);
  }

  // Drops the nodes no triangle uses (a clipped subdomain's column nodes), renumbering the rest.
  void dropUnusedNodes() {
    std::vector<int> renumber(mesh_.nodes.size(), -1);
    for (const auto& t : mesh_.triangles)
      for (int node : t) renumber[node] = 0;
    int kept = 0;
    for (size_t i = 0; i < renumber.size(); ++i) {
      if (renumber[i] < 0) continue;
      renumber[i] = kept;
      mesh_.nodes[kept] = mesh_.nodes[i];
      motion_.freedom[kept] = motion_.freedom[i];
      motion_.slide[kept] = motion_.slide[i];
      ++kept;
    }
    mesh_.nodes.resize(kept);
    motion_.freedom.resize(kept);
    motion_.slide.resize(kept);
    for (auto& t : mesh_.triangles)
      for (int& node : t) node = renumber[node];
    for (auto& e : mesh_.boundary) {
      e.a = renumber[e.a];
      e.b = renumber[e.b];
    }
    for (Slide& sl : motion_.slide) {
      if (sl.prev >= 0) sl.prev = renumber[sl.prev];
      if (sl.next >= 0) sl.next = renumber[sl.next];
    }
  }

  void meshSubdomain(int s) {
    const Subdomain& sd = d_.subdomains[s];
    const bool reflex = sd.boundary.empty();
    const int va =
        reflex ? d_.edges[sd.rib_a >= 0 ? sd.rib_a : sd.rib_b].v1 : d_.edges[sd.boundary.front()].v0;
    const int vb = reflex ? va : d_.edges[sd.boundary.back()].v1;
    const int top_a = sd.rib_a >= 0 ? d_.edges[sd.rib_a].v0 : va;

    // Tops of the columns from the a side to the b side, with their spacing; a sector's far side is
    // its apex, the top of every column.
    std::vector<int> tops, top_branch;
    std::vector<double> top_spacing;
    if (sd.far.empty()) {
      tops = {vertexNode(top_a), vertexNode(top_a)};
      top_branch = {-1, -1};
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
        top_branch.push_back(d_.edges[forward ? *it : ~*it].branch);
        top_spacing.push_back(en.spacing[at]);
      }
    }

    const Column first = ribColumn(sd.rib_a, va), last = ribColumn(sd.rib_b, vb);
    std::vector<ColumnEnds> inner;
    BoundaryChain chain;
    if (reflex && first.size() > 1 && last.size() > 1 && tops.size() > 2) {
      const size_t first_triangle = mesh_.triangles.size();
      meshFan(s, vertexNode(va), h_[va], first, last, tops, top_spacing);
      if (!folded(first_triangle)) return;
      // A far side not in view of the vertex all along folds the rings: the strips instead.
      dropTriangles(first_triangle);
    }
    if (reflex) {
      for (size_t i = 1; i + 1 < tops.size(); ++i)
        inner.push_back({0.0, vertexNode(va), tops[i], static_cast<int>(i), h_[va], top_spacing[i]});
    } else {
      chain = boundaryChain(sd);
      inner = interiorColumns(sd, chain, tops, top_branch, top_spacing);
    }
    // A sector (a convex arc's, all its columns up to the centre) is meshed as a fan round the centre:
    // its columns are only their ends.
    const bool sector = sd.far.empty() && !reflex && first.size() > 1 && last.size() > 1 && !inner.empty();
    std::vector<Column> columns{first};
    std::vector<double> bottom_s{0.0};
    std::vector<double> bottom_h{sd.rib_a >= 0 ? ribSpacing(sd.rib_a, false) : 0.0};
    const int m = static_cast<int>(inner.size()) + 1;
    const int k = static_cast<int>(first.size()), l = static_cast<int>(last.size());
    // A column between the same two nodes as the one before it (a fan's foot on a kept rib's, a kept
    // rib on a side) is left out: its nodes would be a second row at the same places.
    auto same = [](const Column& x, int bottom, int top) { return x.front() == bottom && x.back() == top; };
    for (int i = 1; i < m; ++i) {
      const ColumnEnds& c = inner[i - 1];
      if (same(columns.back(), c.bottom, c.top)) continue;
      // Equation (11) between the end columns, but in a subdomain longer along the boundary than its
      // columns (one merged along a chain of elements, an ellipse's half, is much wider inside than
      // at its ribs) never coarser than the column's own spacing. A narrow one keeps (11): nodes up
      // its long columns would only cut it into slivers.
      const double length = distance(mesh_.nodes[c.bottom], mesh_.nodes[c.top]);
      const int own =
          !reflex && chain.total() >= length ? segmentCount(length, c.hb > 0 ? c.hb : c.ht, c.ht) + 1 : 0;
      columns.push_back(
          column(c.bottom, c.top, sector ? 2 : std::max({2, equation11(i, m, k, l), own}), c.hb, c.ht));
      bottom_s.push_back(c.s);
      bottom_h.push_back(c.hb);
    }
    if (columns.size() > 1 && same(columns.back(), last.front(), last.back())) {
      unused_ = unused_ || columns.back().size() > 2;  // its nodes are dropped before improving
      columns.pop_back();
      bottom_s.pop_back();
      bottom_h.pop_back();
    }
    columns.push_back(last);
    bottom_s.push_back(reflex ? 0.0 : chain.total());
    bottom_h.push_back(sd.rib_b >= 0 ? ribSpacing(sd.rib_b, false) : 0.0);
    // The element under a stretch of the boundary: that of the chain edge under its middle.
    auto elementUnder = [&](double s0, double s1) {
      if (reflex) return sd.element;
      return d_.edges[chain.edges[chain.edgeAt(0.5 * (s0 + s1))]].element;
    };
    const size_t first_triangle = mesh_.triangles.size();
    if (sector) {
      // Out from the centre: rib b, the bottoms from b to a (clockwise round it), rib a.
      std::vector<int> outer;
      std::vector<double> outer_h;
      const std::vector<size_t> order = alongBoundary(bottom_s);
      for (auto it = order.rbegin(); it != order.rend(); ++it) {
        if (!outer.empty() && outer.back() == columns[*it].front()) continue;
        outer.push_back(columns[*it].front());
        outer_h.push_back(bottom_h[*it]);
      }
      const Column from_b(last.rbegin(), last.rend()), from_a(first.rbegin(), first.rend());
      meshFan(s, first.back(), h_[d_.edges[sd.rib_a].v0], from_b, from_a, outer, outer_h);
    } else {
      for (size_t c = 0; c + 1 < columns.size(); ++c)
        strip(columns[c], columns[c + 1], s, elementUnder(bottom_s[c], bottom_s[c + 1]));
    }
    // Columns whose bottoms are out of order along the boundary (a far side that does not project in
    // order, e.g. round a whole loop) cross: their strips skip boundary nodes even where no triangle
    // inverts.
    const bool crossing = !std::is_sorted(bottom_s.begin(), bottom_s.end());
    if (crossing || folded(first_triangle)) clipSubdomain(s, first_triangle, columns, bottom_s, tops);
    if (reflex) return;
    // Boundary edges, and the feet made here slide along their chain edge between their neighbours.
    std::vector<size_t> feet;  // column indices of the distinct bottoms
    for (size_t c : alongBoundary(bottom_s))
      if (feet.empty() || columns[feet.back()].front() != columns[c].front()) feet.push_back(c);
    for (size_t f = 0; f + 1 < feet.size(); ++f) {
      const MatElement& el = axis_.elements[elementUnder(bottom_s[feet[f]], bottom_s[feet[f + 1]])];
      mesh_.boundary.push_back({columns[feet[f]].front(), columns[feet[f + 1]].front(), el.loop, el.element});
    }
    is_foot_.resize(mesh_.nodes.size(), 0);
    for (size_t f = 1; f + 1 < feet.size(); ++f) {
      const int node = columns[feet[f]].front();
      if (!is_foot_[node]) continue;
      size_t edge = 0;
      double local = 0.0;
      chainPoint(chain, bottom_s[feet[f]], &edge, &local);
      // A foot exactly at a joint is a vertex node, fixed; the others are inside their edge.
      motion_.freedom[node] = NodeFreedom::Slide;
      motion_.slide[node] = {chain.edges[edge], local, columns[feet[f - 1]].front(),
                             columns[feet[f + 1]].front()};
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
