// Decomposition of a region into three- and four-sided subdomains (Gursoy & Patrikalakis 1992, 4.2.1,
// Algorithm 3's first half): every Voronoi region is cut by the ribs from the branch points on its
// boundary to their projections (feet) on the region's boundary element, so that each piece of the
// element faces exactly one MA branch. A reflex vertex maps all its branches onto itself: its region
// becomes a fan of three-sided subdomains. A branch that is itself normal to the element at one of its
// ends (the Voronoi edges at reflex and flat vertices) is a rib, not a subdomain's far side. The centre of
// a convex arc, where a final branch point can sit, has no single foot: each branch arriving there
// defines its own (the limit along the branch), and the sector between two of them is a three-sided
// subdomain whose far side shrinks to the centre.
//
// The processing rules of 4.2.2 then reshape badly shaped subdomains (rules.cpp).
#include <matmesh/decompose.hpp>

#include "element_param.hpp"
#include "piece.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace matmesh {

const char* ruleName(Rule r) {
  switch (r) {
    case Rule::MergedShortBranch: return "merged short branch";
    case Rule::EliminatedShortBranch: return "eliminated short branch";
    case Rule::MovedApex: return "moved apex";
    case Rule::RemovedReflexRegion: return "removed reflex region";
    case Rule::MergedNarrowTriangle: return "merged narrow triangle";
  }
  return "?";
}

namespace {

using detail::elementLength;
using detail::Foot;
using detail::Piece;
using detail::elementPoint;
using detail::footParam;

class Builder {
 public:
  Builder(const MedialAxis& axis, const DecomposeParams& params) : axis_(axis), params_(params) {
    d_.tolerance = axis.tolerance;
    bp_vertex_.assign(axis.branch_points.size(), -1);
    branch_edge_.assign(axis.branches.size(), -1);
    // Branch points joined by a branch of length zero (a vertex of degree four or more that the axis
    // gives as two of degree three) are one vertex: its feet and ribs would otherwise come twice.
    same_.resize(axis.branch_points.size());
    for (size_t i = 0; i < same_.size(); ++i) same_[i] = static_cast<int>(i);
    for (const auto& b : axis.branches) {
      if (b.start < 0 || b.end < 0) continue;
      if (distance(axis.branch_points[b.start].position, axis.branch_points[b.end].position) <= snap())
        same_[find(b.start)] = find(b.end);
    }
  }

  Decomposition run() {
    for (const auto& b : axis_.branches) {
      if (b.start < 0 || b.end < 0) return fail("closed MA branch (concentric circles) is not decomposed");
    }
    for (int b = 0; b < static_cast<int>(axis_.branches.size()); ++b) addRibBranch(b);
    for (int region = 0; region < static_cast<int>(axis_.regions.size()); ++region) {
      if (!addRegion(region)) return std::move(d_);
    }
    linkNeighbours();
    return std::move(d_);
  }

 private:
  const MedialAxis& axis_;
  const DecomposeParams& params_;
  Decomposition d_;
  std::vector<int> same_;         // union-find of coincident branch points
  std::vector<int> bp_vertex_;    // branch point (its representative) -> vertex
  std::vector<int> branch_edge_;  // MA branch -> edge (when it is a far side)
  std::map<std::pair<int, int>, int> feet_;  // (vertex, element) -> foot vertex
  std::map<std::pair<int, int>, int> ribs_;  // (upper vertex, foot vertex) -> rib edge

  Decomposition fail(std::string why) {
    Decomposition e;
    e.tolerance = axis_.tolerance;
    e.error = std::move(why);
    return e;
  }

  // Lengths below this are zero: feet this near an element's end are that end, branch points this near
  // each other one point.
  double snap() const { return 1e3 * axis_.tolerance; }

  int find(int bp) {
    while (same_[bp] != bp) bp = same_[bp] = same_[same_[bp]];
    return bp;
  }

  int pointVertex(int bp) {
    bp = find(bp);
    if (bp_vertex_[bp] < 0) {
      const BranchPoint& p = axis_.branch_points[bp];
      bp_vertex_[bp] = static_cast<int>(d_.vertices.size());
      d_.vertices.push_back({p.position, p.h, bp, -1});
    }
    return bp_vertex_[bp];
  }

  // A convex arc's centre (a final branch point of radius = the arc's) has no foot of its own.
  bool isPole(const MatElement& e, int bp) const {
    return e.kind == MatElement::Kind::Arc && e.ccw &&
           distance(axis_.branch_points[bp].position, e.center) <= 1e3 * axis_.tolerance;
  }

  // The foot of branch point `bp` (an end of half-edge `h`) on element `ei`, whose end points are the
  // branch points `first` (u = 0) and `last` (u = 1).
  // With `make` false, a foot inside the element is not made: its vertex is -1.
  Foot foot(int ei, int bp, const HalfEdge& h, int first, int last, bool make = true) {
    const MatElement& e = axis_.elements[ei];
    if (e.kind == MatElement::Kind::ReflexVertex) return {0.0, pointVertex(first)};
    const Vec2 p = axis_.branch_points[bp].position;
    Vec2 dir{0.0};
    if (isPole(e, bp)) {
      // The limit of the foot along the branch arriving at the centre: the direction from the centre
      // to a point of the branch a little way off.
      const MaBranch& b = axis_.branches[h.index];
      const bool at_start = b.start == bp;
      dir = b.pointAt(at_start ? 1e-3 : 1.0 - 1e-3) - e.center;
      if (b.curve.kind == MaCurve::Kind::Line) dir = b.pointAt(at_start ? 1.0 : 0.0) - e.center;
    }
    const double u = footParam(e, p, dir);
    const double len = elementLength(e, 0.0, 1.0);
    const double snap = this->snap();
    if (u * len <= snap) return {0.0, pointVertex(first)};
    if ((1.0 - u) * len <= snap) return {1.0, pointVertex(last)};
    if (!make) return {u, -1};
    // A foot in the element's interior belongs to this element alone; a pole has one per side.
    const auto key = std::make_pair(isPole(e, bp) ? -1 - static_cast<int>(d_.vertices.size()) : pointVertex(bp), ei);
    auto [it, inserted] = feet_.try_emplace(key, -1);
    if (inserted) {
      it->second = static_cast<int>(d_.vertices.size());
      d_.vertices.push_back({elementPoint(e, u), 0.0, -1, ei});
    }
    return {u, it->second};
  }

  // The rib from vertex `upper` (a branch point) down to its foot `lower` on element `ei`.
  int rib(int upper, int lower, int ei) {
    auto [it, inserted] = ribs_.try_emplace({upper, lower}, -1);
    if (inserted) {
      it->second = static_cast<int>(d_.edges.size());
      DecompositionEdge e;
      e.kind = DecompositionEdge::Kind::Segment;
      e.v0 = upper;
      e.v1 = lower;
      e.element = ei;
      e.rib = true;
      d_.edges.push_back(e);
    }
    return it->second;
  }

  // A branch from a boundary vertex V that is normal, at V, to one of its two elements is a rib of
  // that element's region, and may be the far side of a subdomain of the other element's (a convex
  // vertex so flat that its bisector is within the snap of the normal). It must be one edge for both,
  // made here first as a rib (from its other end down to V) so that either region finds it.
  void addRibBranch(int branch) {
    const MaBranch& b = axis_.branches[branch];
    for (const auto& [v, q] : {std::pair{b.start, b.end}, std::pair{b.end, b.start}}) {
      if (axis_.branch_points[v].h != 0.0 || pointVertex(v) == pointVertex(q)) continue;
      for (int ei : {b.element_a, b.element_b}) {
        const HalfEdge& eh = axis_.half_edges[axis_.regions[ei].half_edge];
        HalfEdge along;
        along.index = branch;
        if (foot(ei, q, along, eh.origin, eh.target, false).vertex != pointVertex(v)) continue;
        DecompositionEdge e;
        e.kind = DecompositionEdge::Kind::Branch;
        e.v0 = pointVertex(q);
        e.v1 = pointVertex(v);
        e.element = ei;
        e.branch = branch;
        e.s0 = q == b.start ? b.t0 : b.t1;
        e.s1 = q == b.start ? b.t1 : b.t0;
        e.rib = true;
        branch_edge_[branch] = static_cast<int>(d_.edges.size());
        ribs_[{e.v0, e.v1}] = branch_edge_[branch];
        d_.edges.push_back(e);
        return;
      }
    }
  }

  int branchEdge(int branch) {
    if (branch_edge_[branch] < 0) {
      const MaBranch& b = axis_.branches[branch];
      DecompositionEdge e;
      e.kind = DecompositionEdge::Kind::Branch;
      e.v0 = pointVertex(b.start);
      e.v1 = pointVertex(b.end);
      e.branch = branch;
      e.s0 = b.t0;
      e.s1 = b.t1;
      branch_edge_[branch] = static_cast<int>(d_.edges.size());
      d_.edges.push_back(e);
    }
    return branch_edge_[branch];
  }

  int boundaryEdge(int ei, const Foot& a, const Foot& b) {
    DecompositionEdge e;
    e.kind = DecompositionEdge::Kind::Boundary;
    e.v0 = a.vertex;
    e.v1 = b.vertex;
    e.element = ei;
    e.s0 = a.u;
    e.s1 = b.u;
    d_.edges.push_back(e);
    return static_cast<int>(d_.edges.size()) - 1;
  }

  // Sets the subdomain on the left or right of edge `edge` walked forward (true) or backward.
  void attach(int edge, bool forward, int s) {
    DecompositionEdge& e = d_.edges[edge];
    int& side = forward ? e.left : e.right;
    side = s;
  }

  double radiusAt(int vertex) const { return d_.vertices[vertex].r; }

  // One subdomain from its piece: boundary a → b, rib b → top_b, far side top_b → top_a, rib top_a → a.
  void addSubdomain(int ei, const Piece& p) {
    const MatElement& e = axis_.elements[ei];
    Subdomain s;
    s.element = ei;
    s.branch = p.branch;
    s.rules = p.rules;
    const int index = static_cast<int>(d_.subdomains.size());
    if (e.kind != MatElement::Kind::ReflexVertex) {
      s.boundary = boundaryEdge(ei, p.a, p.b);
      attach(s.boundary, true, index);
    }
    if (p.top_b != p.b.vertex) {
      s.rib_b = rib(p.top_b, p.b.vertex, ei);
      attach(s.rib_b, false, index);
    }
    s.length_scale = std::max(radiusAt(p.top_a), radiusAt(p.top_b));
    for (int f : p.far) {
      const int edge = f >= 0 ? f : ~f;
      attach(edge, f >= 0, index);
      s.length_scale = std::max({s.length_scale, radiusAt(d_.edges[edge].v0), radiusAt(d_.edges[edge].v1)});
    }
    s.far = p.far;
    if (p.top_a != p.a.vertex) {
      s.rib_a = rib(p.top_a, p.a.vertex, ei);
      attach(s.rib_a, true, index);
    }
    // The far side counts as one side, except where it alone closes a triangle over the boundary.
    const int ribs = (s.rib_a >= 0) + (s.rib_b >= 0);
    const int far_sides = p.far.empty() ? 0 : (ribs == 0 && p.far.size() >= 2 ? 2 : 1);
    s.sides = e.kind == MatElement::Kind::ReflexVertex ? 3 : 1 + ribs + far_sides;
    d_.subdomains.push_back(std::move(s));
  }

  bool addRegion(int region) {
    const VoronoiRegion& vr = axis_.regions[region];
    const HalfEdge& eh = axis_.half_edges[vr.half_edge];
    const int ei = eh.index;
    const MatElement& e = axis_.elements[ei];
    const bool reflex = e.kind == MatElement::Kind::ReflexVertex;
    const int first = eh.origin, last = eh.target;
    pointVertex(first);
    pointVertex(last);
    std::vector<Piece> pieces;
    // Walk the branches from the element's end back to its start; feet run from u = 1 down to 0.
    Foot previous_foot{1.0, pointVertex(last)};
    size_t steps = 0;
    for (int h = eh.next; h != vr.half_edge; h = axis_.half_edges[h].next) {
      if (++steps > axis_.half_edges.size()) {
        d_ = fail("Voronoi region of element " + std::to_string(ei) + " does not close");
        return false;
      }
      const HalfEdge& he = axis_.half_edges[h];
      const Foot b = foot(ei, he.origin, he, first, last);
      const Foot a = foot(ei, he.target, he, first, last);
      const int top_b = pointVertex(he.origin), top_a = pointVertex(he.target);
      // A pole between the previous half-edge and this one: the sector of the arc between their feet.
      if (!reflex && previous_foot.vertex != b.vertex && b.u < previous_foot.u) {
        pieces.push_back({b, previous_foot, top_b, top_b, {}, -1, 0});
      }
      previous_foot = a;
      if (top_a == top_b) continue;  // a branch of length zero
      const bool degenerate = reflex ? (top_a == a.vertex || top_b == b.vertex)
                                     : (a.vertex == b.vertex || top_a == b.vertex || top_b == a.vertex);
      if (degenerate) continue;  // the branch is a rib (normal to the element at one of its ends)
      if (a.u > b.u) {
        d_ = fail("feet out of order in the Voronoi region of element " + std::to_string(ei) + " near (" +
                  std::to_string(axis_.branch_points[he.target].position.x) + ", " +
                  std::to_string(axis_.branch_points[he.target].position.y) + ")");
        return false;
      }
      const int far = branchEdge(he.index);
      pieces.push_back({a, b, top_a, top_b, {d_.edges[far].v0 == top_b ? far : ~far}, he.index, 0});
    }
    if (!reflex && previous_foot.vertex != pointVertex(first) && previous_foot.u > 0.0) {
      d_ = fail("Voronoi region of element " + std::to_string(ei) + " does not reach its start");
      return false;
    }
    if (params_.merge_narrow) detail::mergeNarrowPieces(axis_, d_, ei, params_, pieces, d_.rules);
    for (const Piece& p : pieces) addSubdomain(ei, p);
    return true;
  }

  void linkNeighbours() {
    for (const auto& e : d_.edges) {
      if (e.left < 0 || e.right < 0) continue;
      d_.subdomains[e.left].neighbours.push_back(e.right);
      d_.subdomains[e.right].neighbours.push_back(e.left);
    }
    for (auto& s : d_.subdomains) {
      std::sort(s.neighbours.begin(), s.neighbours.end());
      s.neighbours.erase(std::unique(s.neighbours.begin(), s.neighbours.end()), s.neighbours.end());
    }
  }
};

}  // namespace

Decomposition decompose(const MedialAxis& axis, const DecomposeParams& params) {
  if (!axis.error.empty()) {
    Decomposition d;
    d.error = "medial axis has an error: " + axis.error;
    return d;
  }
  return Builder(axis, params).run();
}

}  // namespace matmesh
