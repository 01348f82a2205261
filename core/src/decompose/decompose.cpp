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
// Elements joined at artificial joints (a curve approximated by arcs, a circle drawn as a polygon) are
// decomposed together as one chain: the Voronoi edges at those joints lie inside the chain's regions.
// The processing rules of 4.2.1 and 4.2.2 then merge badly shaped pieces (rules.cpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <matmesh/decompose.hpp>
#include <unordered_map>

#include "element_param.hpp"
#include "piece.hpp"

namespace matmesh {

int detail::sideCount(const Subdomain& s) {
  // The far side counts as one side, except where it alone closes a triangle over the boundary.
  const int ribs = (s.rib_a >= 0) + (s.rib_b >= 0);
  const int far_sides = s.far.empty() ? 0 : (ribs == 0 && s.far.size() >= 2 ? 2 : 1);
  return s.boundary.empty() ? 3 : 1 + ribs + far_sides;
}

const char* ruleName(Rule r) {
  switch (r) {
    case Rule::MergedShortBranch:
      return "merged short branch";
    case Rule::MergedNarrowTriangle:
      return "merged narrow triangle";
    case Rule::JoinedShortElements:
      return "joined short elements";
    case Rule::RemovedReflexRegion:
      return "removed reflex region";
    case Rule::KilledShortBranch:
      return "killed short branch";
  }
  return "?";
}

namespace {

using detail::Chain;
using detail::elementLength;
using detail::elementPoint;
using detail::Foot;
using detail::footParam;
using detail::Piece;

class Builder {
 public:
  Builder(const MedialAxis& axis, const DecomposeParams& params) : axis_(axis), params_(params) {
    d_.tolerance = axis.tolerance;
    bp_vertex_.assign(axis.branch_points.size(), -1);
    branch_edge_.assign(axis.branches.size(), -1);
    chain_index_.assign(axis.elements.size(), -1);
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
    for (const auto& members : chains()) {
      if (!addChain(members)) return std::move(d_);
    }
    if (params_.merge_narrow) detail::killShortBranches(axis_, params_.short_branch, d_);
    dropUnusedEdges();
    linkNeighbours();
    return std::move(d_);
  }

 private:
  const MedialAxis& axis_;
  const DecomposeParams& params_;
  Decomposition d_;
  std::vector<int> same_;                    // union-find of coincident branch points
  std::vector<int> bp_vertex_;               // branch point (its representative) -> vertex
  std::vector<int> branch_edge_;             // MA branch -> edge (when it is a far side)
  std::vector<int> chain_index_;             // element -> its index in the chain being decomposed, else -1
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
    // From the point the vertex stands for: coincident branch points (a branch of length zero) whose
    // feet fell either side of a snap would leave the sliver between them in no subdomain.
    const Vec2 p = axis_.branch_points[find(bp)].position;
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
    // Relative to the rib as well: at a nearly flat joint the bisector leaves the vertex within an
    // angle of the normal that no absolute length catches, and a foot a hair off the vertex would cut
    // a sliver of the region that no subdomain holds. With the rules, a foot within 1/20 of its rib
    // (and a quarter of its line) from the vertex goes to the vertex, the rib turning by at most 3°: a
    // boundary node that near a joint only makes slivers. (Not on arcs: a rib off the radius of a
    // concave arc can cross its neighbour.)
    const double rib_length = distance(p, elementPoint(e, u));
    const double snap = std::max({this->snap(), 1e-4 * rib_length,
                                  params_.merge_narrow && (e.kind == MatElement::Kind::Line || e.ccw)
                                      ? std::min(0.02 * rib_length, 0.25 * len)
                                      : 0.0});
    if (u * len <= snap) return {0.0, pointVertex(first)};
    if ((1.0 - u) * len <= snap) return {1.0, pointVertex(last)};
    if (!make) return {u, -1};
    // A foot in the element's interior belongs to this element alone; a pole has one per side.
    const auto key =
        std::make_pair(isPole(e, bp) ? -1 - static_cast<int>(d_.vertices.size()) : pointVertex(bp), ei);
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

  // The direction in which element e leaves its start (at_end false) or arrives at its end.
  static Vec2 tangent(const MatElement& e, bool at_end) {
    if (e.kind == MatElement::Kind::Line) return (e.end - e.start) / distance(e.start, e.end);
    const Vec2 r = (at_end ? e.end : e.start) - e.center;
    const Vec2 t = perpLeft(r) / norm(r);
    return e.ccw ? t : -t;
  }

  // Whether the joint from element e to the next one along its loop is artificial: it turns by less
  // than the limit and starts no MA branch (a convex vertex below TA has one); a reflex vertex element
  // joins both its neighbours when the loop turns by less than the limit there.
  bool smoothJoint(int e) const {
    const MatElement& a = axis_.elements[e];
    const MatElement& b = axis_.elements[a.next];
    const int before = a.kind == MatElement::Kind::ReflexVertex ? a.prev : e;
    const int after = b.kind == MatElement::Kind::ReflexVertex ? b.next : a.next;
    if (axis_.elements[before].kind == MatElement::Kind::ReflexVertex ||
        axis_.elements[after].kind == MatElement::Kind::ReflexVertex)
      return false;
    const Vec2 t0 = tangent(axis_.elements[before], true), t1 = tangent(axis_.elements[after], false);
    const double turn = std::abs(std::atan2(cross(t0, t1), dot(t0, t1)));
    if (turn > params_.smooth_joint_deg * kPi / 180.0) return false;
    if (a.kind == MatElement::Kind::ReflexVertex || b.kind == MatElement::Kind::ReflexVertex) return true;
    const int joint = axis_.half_edges[axis_.regions[e].half_edge].target;
    return axis_.branch_points[joint].kind == BranchPoint::Kind::BoundaryVertex;
  }

  // The chains: every loop cut at its joints that are not artificial (at one joint, the sharpest,
  // when all are: a chain does not close on itself). Without the rules, every element alone.
  std::vector<std::vector<int>> chains() const {
    std::vector<std::vector<int>> out;
    const int n = static_cast<int>(axis_.elements.size());
    std::vector<char> seen(n, 0);
    for (int e0 = 0; e0 < n; ++e0) {
      if (seen[e0]) continue;
      // This loop's elements, and where to start: after a joint that is not artificial.
      std::vector<int> loop;
      int start = -1;
      size_t steps = 0;
      for (int e = e0; steps == 0 || e != e0; e = axis_.elements[e].next, ++steps) {
        loop.push_back(e);
        if (start < 0 && !(params_.merge_narrow && smoothJoint(axis_.elements[e].prev))) start = e;
        if (steps > static_cast<size_t>(n)) break;
      }
      for (int e : loop) seen[e] = 1;
      if (start < 0) start = e0;  // every joint artificial: cut at the loop's first element
      std::vector<int> chain{start};
      for (int e = axis_.elements[start].next; e != start; e = axis_.elements[e].next) {
        if (!(params_.merge_narrow && smoothJoint(axis_.elements[e].prev))) {
          out.push_back(std::move(chain));
          chain.clear();
        }
        chain.push_back(e);
      }
      out.push_back(std::move(chain));
    }
    return out;
  }

  // One subdomain from its piece: boundary a → b (an edge per element it crosses), rib b → top_b, far
  // side top_b → top_a, rib top_a → a.
  void addSubdomain(const Chain& chain, const Piece& p) {
    Subdomain s;
    s.branch = p.branch;
    s.rules = p.rules;
    s.inner = p.inner;
    const int index = static_cast<int>(d_.subdomains.size());
    double longest = -1.0;
    const int last_member = static_cast<int>(chain.members.size()) - 1;
    for (int j = std::min(static_cast<int>(p.a.u), last_member); j <= last_member && j < p.b.u; ++j) {
      const int ei = chain.members[j];
      const double lo = std::max(p.a.u, static_cast<double>(j)), hi = std::min(p.b.u, j + 1.0);
      const double length = chain.length(lo, hi);
      if (length > longest) {
        longest = length;
        s.element = ei;
      }
      if (!(length > 0)) continue;
      const HalfEdge& eh = axis_.half_edges[axis_.regions[ei].half_edge];
      const Foot from{lo - j, lo == p.a.u ? p.a.vertex : pointVertex(eh.origin)};
      const Foot to{hi - j, hi == p.b.u ? p.b.vertex : pointVertex(eh.target)};
      s.boundary.push_back(boundaryEdge(ei, from, to));
      attach(s.boundary.back(), true, index);
    }
    if (s.element < 0) s.element = chain.members[std::min(static_cast<int>(p.a.u), last_member)];
    const int rib_element = s.element;
    if (p.top_b != p.b.vertex) {
      s.rib_b = rib(p.top_b, p.b.vertex, rib_element);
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
      s.rib_a = rib(p.top_a, p.a.vertex, rib_element);
      attach(s.rib_a, true, index);
    }
    s.sides = detail::sideCount(s);
    d_.subdomains.push_back(std::move(s));
  }

  // Whether the branch from top_b to top_a, whose feet snapped to one vertex, still bounds a triangle
  // over it (a nearly flat joint: its Voronoi edge and the rib of a branch point a hair away). However
  // thin, it is then a piece with no boundary, as at a reflex vertex: were it dropped, the two ribs to
  // the vertex would be two edges with a gap between them in the mesh.
  bool triangleOver(int foot, int top_a, int top_b) const {
    return orient(d_.vertices[foot].position, d_.vertices[top_b].position, d_.vertices[top_a].position) > 0;
  }

  // Whether half-edge `he` is the Voronoi edge at a joint inside the chain (between members i and i + 1,
  // at the end of member i): not a side of the chain's regions but inside them.
  bool jointEdge(const HalfEdge& he, const std::vector<int>& members) {
    if (he.kind != HalfEdge::Kind::Branch || he.twin < 0 || !axis_.branches[he.index].voronoi_edge)
      return false;
    const int i = chain_index_[axis_.regions[he.region].element];
    const int j = chain_index_[axis_.regions[axis_.half_edges[he.twin].region].element];
    if (i < 0 || j < 0 || std::abs(i - j) != 1) return false;
    const int joint = axis_.half_edges[axis_.regions[members[std::min(i, j)]].half_edge].target;
    return find(he.origin) == find(joint) || find(he.target) == find(joint);
  }

  bool addChain(const std::vector<int>& members) {
    Chain chain;
    chain.members = members;
    chain.prefix.push_back(0.0);
    for (int e : members)
      chain.prefix.push_back(chain.prefix.back() + elementLength(axis_.elements[e], 0.0, 1.0));
    for (size_t i = 0; i < members.size(); ++i) chain_index_[members[i]] = static_cast<int>(i);
    const int k = static_cast<int>(members.size());
    const int start_h = axis_.regions[members.back()].half_edge;
    const int end_h = axis_.regions[members.front()].half_edge;
    std::vector<Piece> pieces;
    // Walk the far side from the chain's end back to its start, stepping over the joint edges; feet
    // run from U = k down to 0.
    Foot previous_foot{static_cast<double>(k), pointVertex(axis_.half_edges[start_h].target)};
    size_t steps = 0;
    for (int h = axis_.half_edges[start_h].next; h != end_h;) {
      const HalfEdge& he = axis_.half_edges[h];
      if (++steps > axis_.half_edges.size() || he.kind == HalfEdge::Kind::Element) {
        d_ = fail("the Voronoi regions of elements " + std::to_string(members.front()) + " to " +
                  std::to_string(members.back()) + " do not close");
        return false;
      }
      const int ei = axis_.regions[he.region].element;
      if (jointEdge(he, members)) {
        h = axis_.half_edges[he.twin].next;
        continue;
      }
      h = he.next;
      const int j = chain_index_[ei];
      const HalfEdge& eh = axis_.half_edges[axis_.regions[ei].half_edge];
      const MatElement& e = axis_.elements[ei];
      const bool reflex = e.kind == MatElement::Kind::ReflexVertex;
      Foot b = foot(ei, he.origin, he, eh.origin, eh.target);
      Foot a = foot(ei, he.target, he, eh.origin, eh.target);
      a.u += j;
      b.u += j;
      const int top_b = pointVertex(he.origin), top_a = pointVertex(he.target);
      // A pole or an oblique joint between the previous half-edge and this one: the sector between
      // their feet, all of it facing one branch point.
      // (At a chain round a whole loop, cut at one vertex, both ends are that vertex; a reflex vertex
      // member spans no length, so its feet and its neighbours' there are one point.)
      if (b.u < previous_foot.u && chain.length(b.u, previous_foot.u) > snap()) {
        pieces.push_back({b, previous_foot, top_b, top_b, {}, -1, 0, {}});
      }
      previous_foot = a;
      if (top_a == top_b) continue;  // a branch of length zero
      const bool degenerate = reflex ? (top_a == a.vertex || top_b == b.vertex)
                                     : (top_a == b.vertex || top_b == a.vertex ||
                                        (a.vertex == b.vertex && !triangleOver(a.vertex, top_a, top_b)));
      if (degenerate) continue;  // the branch is a rib (normal to the element at one of its ends)
      if (a.u > b.u) {
        d_ = fail("feet out of order in the Voronoi region of element " + std::to_string(ei) + " near (" +
                  std::to_string(axis_.branch_points[he.target].position.x) + ", " +
                  std::to_string(axis_.branch_points[he.target].position.y) + ")");
        return false;
      }
      const int far = branchEdge(he.index);
      pieces.push_back({a, b, top_a, top_b, {d_.edges[far].v0 == top_b ? far : ~far}, he.index, 0, {}});
    }
    if (previous_foot.vertex != pointVertex(axis_.half_edges[end_h].origin) && previous_foot.u > 0.0) {
      d_ = fail("the Voronoi region of element " + std::to_string(members.front()) +
                " does not reach its start");
      return false;
    }
    if (params_.merge_narrow) detail::mergeNarrowPieces(axis_, d_, chain, params_, pieces, d_.rules);
    for (const Piece& p : pieces) addSubdomain(chain, p);
    for (int e : members) chain_index_[e] = -1;
    return true;
  }

  // Edges made before the chains were known (ribs at artificial joints) and left inside a chain: no
  // subdomain has them as a side.
  void dropUnusedEdges() {
    std::vector<int> renumber(d_.edges.size(), -1);
    std::vector<DecompositionEdge> kept;
    for (size_t i = 0; i < d_.edges.size(); ++i) {
      if (d_.edges[i].left < 0 && d_.edges[i].right < 0) continue;
      renumber[i] = static_cast<int>(kept.size());
      kept.push_back(d_.edges[i]);
    }
    auto map = [&](int& e) {
      if (e >= 0) e = renumber[e];
    };
    for (Subdomain& s : d_.subdomains) {
      for (int& b : s.boundary) map(b);
      map(s.rib_a);
      map(s.rib_b);
      for (int& f : s.far) f = f >= 0 ? renumber[f] : ~renumber[~f];
    }
    d_.edges = std::move(kept);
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
