// computeMedialAxis: Gursoy & Patrikalakis 3.2-3.4 (Algorithm 1) computed branch by branch.
//
// Design. The paper finds branch points as equidistant points of element pairs and triplets (eq. 6)
// that pass the admissibility test d(p, e_n) >= h for every element (eq. 7), and orders them by offset
// distance (eq. 8): O(n³). We apply the same two tests along each MA branch instead: a branch S(a, b)
// leaves a known branch point on the exact bisector of a and b, and ends at the first point where
// another element e_n comes as close as a and b (eq. 7 stops holding), which is the equidistant point
// of (a, b, e_n) (eq. 6a) nearest along the bisector. Tracing starts at the boundary vertices (convex
// vertices start a bisector, flat vertices their normal; a reflex vertex's normals are left to the
// end, by when most have been traced down from the branch points at their other ends), and every
// branch point found starts the branches between angularly consecutive elements of the point. Only
// the interior is traced (Boost.Polygon builds the whole-plane diagram). Why this and not a kinetic
// wavefront or an incremental whole-plane Voronoi diagram:
//  - simultaneous events (a square's centre, a regular polygon, co-circular points) are no special
//    case: a branch point is a position, and its elements are all elements at distance h within the
//    tolerance, so a degree-k point comes out as one point, never perturbed into k-2 close ones;
//  - arcs need nothing but their site (sites.hpp) and their distance function;
//  - the offset stages follow from the radius function afterwards (initial: local minima of r along a
//    branch; intermediate: fronts merging; final: local maxima), exactly, without simulating fronts.
// The intrusion query is local: the discs along a piece of a branch all touch its two elements, so
// an element coming as close as they do on the piece reaches into the disc at the piece's end, or
// follows along its loop from one that does, or belongs to a hole lying wholly between the two
// elements (see trace). Only the disc at each piece's end is looked up (a uniform grid over the
// elements), with pieces growing until the nearest end found, which costs about the elements near
// the branch's end instead of all those beside it.
#include <matmesh/curves.hpp>
#include <matmesh/mat.hpp>

#include "../geometry/box_grid.hpp"
#include "../geometry/disc_hull.hpp"
#include "../geometry/huge_pages.hpp"
#include "diagram.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace matmesh {
namespace {

using mat::Site;

using mat::NodeElements;

// A node's elements counter-clockwise around it (boundary nodes: see startNodes) are the diagram's.
using Node = mat::DiagramNode;
// Flags by slot: slot s is the edge from a node's elements[s] to elements[s + 1].
using Attached = boost::container::small_vector<char, 4>;

// Which of each node's edges are known (traced or outside), by slot: bits of a word for nodes of up to
// 31 elements (all but a few: a regular polygon's centre has one per side), a list of their own for the
// others. A list per node took 32 bytes a node: 72 MB of the tracer's 1.16 GB on the 10⁶ square plate.
class AttachedSlots {
 public:
  void reserve(size_t nodes) { bits_.reserve(nodes); }
  // A new node's slots, none known.
  void add(size_t count) {
    bits_.push_back(count > kInline ? kWide : 0);
    if (count > kInline) wide_[static_cast<int>(bits_.size()) - 1].assign(count, 0);
  }
  bool get(int node, int s) const {
    return bits_[node] & kWide ? wide_.at(node)[s] != 0 : (bits_[node] >> s & 1) != 0;
  }
  void set(int node, int s) {
    if (bits_[node] & kWide) {
      wide_.at(node)[s] = 1;
    } else {
      bits_[node] |= uint32_t{1} << s;
    }
  }
  // Node's slots from scratch (its elements changed).
  void assign(int node, const Attached& now) {
    if (now.size() > kInline) {
      bits_[node] = kWide;
      wide_[node].assign(now.begin(), now.end());
      return;
    }
    wide_.erase(node);
    bits_[node] = 0;
    for (size_t s = 0; s < now.size(); ++s) bits_[node] |= uint32_t{now[s] != 0} << s;
  }

 private:
  static constexpr size_t kInline = 31;
  static constexpr uint32_t kWide = uint32_t{1} << 31;
  HugeVector<uint32_t> bits_;
  std::unordered_map<int, std::vector<char>> wide_;
};

Box elementBox(const MatElement& e) {
  Box b;
  if (e.kind == MatElement::Kind::Arc) {
    return boundingBox(Element{Arc{e.center, e.radius, e.start, e.end, e.ccw}});
  }
  b.add(e.start);
  b.add(e.end);
  return b;
}

struct Tracer {
  const std::vector<MatElement>& el;
  HugeVector<Site> sites;
  double diag = 1.0, tol = 1e-9;  // tol: absolute, equality of distances and positions
  double mean_length = 0.0;       // of the elements: the first piece of a branch searched for its end
  // The origin of the frame the elements are given in (see computeMedialAxis): positions in messages
  // are those of the shape.
  Vec2 frame{0.0};
  BoxGrid index;
  // A point of each hole (loop h > 0: hole_point[h]) and the range of each loop's elements, for holes
  // that could lie wholly inside the region a branch sweeps (see trace).
  std::vector<int> loop_begin;
  std::vector<Vec2> hole_point;
  // Points of each hole farthest left, right, down and up (element start points): a hole lying wholly
  // in the region of a piece has them all near it.
  std::vector<std::array<Vec2, 4>> hole_extremes;
  double least_hole_extent = 0.0;  // the smallest width or height any hole's points span
  BoxGrid hole_points;
  std::vector<int> hole_seen;  // hole_seen[h] == the number of the trace that last solved hole h
  bool hasHoles() const { return hole_point.size() > 1; }
  HugeVector<int> tested;  // tested[g] == the number of the trace that last solved for element g
  HugeVector<int> walked;  // walked[g] == the number of the trace that last reached g in its search
  std::vector<int> inward;  // searchPiece: the elements in a piece's end disc but the branch's two
  Vec2 inward_centre{0.0};   // and that disc (of the branch being traced: radius < 0 before any)
  double inward_radius = -1.0;
  std::vector<std::pair<double, int>> pending;  // searchPiece: those not solved yet, by squared distance
  int trace_count = 0;
  HugeVector<Node> nodes;
  AttachedSlots attached;  // of nodes[i]
  // folded_into[i] >= 0: node i was found to be another computed position of that node (see fold).
  HugeVector<int> folded_into;
  std::vector<MaBranch> edges;
  std::vector<mat::EdgeSides> sides;  // of edges[i]
  // Nodes by position: cells of side 8 near(), so that the nodes within near() of a point lie in its
  // own cell or, near a cell's side, in up to 2 × 2 cells. Cells are hashed into `buckets` (a power of
  // two, about four per element), each the head of a chain of nodes through `in_cell`, which holds
  // each node's position beside the link (the nodes themselves are 72 bytes, one cache miss each
  // along the chain); cells sharing a bucket share its chain, which positions tell apart.
  HugeVector<int> buckets;
  struct CellLink {
    Vec2 x;
    int next;
  };
  HugeVector<CellLink> in_cell;
  double cell = 1.0;
  // A branch to trace: between elements `right` and `left` of the node (counter-clockwise), looked up
  // again when the job runs, as merging may have re-ordered the node's elements.
  struct Job {
    int node, right, left;
  };
  // The interior nodes at element e (for sameVertex): a chain through `links` from first_link[e], of
  // link_count[e] nodes.
  struct Link {
    int node, next;
  };
  HugeVector<Link> links;
  HugeVector<int> first_link, link_count;
  // vertex_node[e]: the boundary node at the end of element e (a reflex vertex element's own), -1
  // where there is none (a loop of one element); handed to the diagram.
  HugeVector<int> vertex_node;
  // Nodes of more than kWideNode elements: (element, slot) pairs, ascending (see slotAt).
  static constexpr size_t kWideNode = 16;
  std::unordered_map<int, std::vector<std::pair<int, int>>> wide_slots;
  // The boundary node at w, an end point of element e.
  int vertexAt(int e, Vec2 w) const {
    if (w == el[e].end) return vertex_node[e];
    return w == el[e].start ? vertex_node[el[e].prev] : -1;
  }
  void link(int e, int node) {
    links.push_back({node, first_link[e]});
    first_link[e] = static_cast<int>(links.size()) - 1;
    ++link_count[e];
  }
  // Branches to trace (see nextJob): the boundary vertices' (`starts`), the branch points' (`jobs`, a
  // stack) and the normals at reflex vertices (`later`).
  std::deque<Job> starts, later;
  std::vector<Job> jobs;
  std::string error;

  Tracer(const std::vector<MatElement>& elements, double diagonal, double tolerance, Vec2 frame_origin)
      : el(elements), diag(diagonal), tol(tolerance), frame(frame_origin),
        index(bounds(elements), elements.size(), 8 * tolerance),
        hole_points(Box{{0, 0}, {1, 1}}, 1), tested(elements.size(), -1), walked(elements.size(), -1),
        cell(std::max(8 * near(), 1e-300)), first_link(elements.size(), -1), link_count(elements.size(), 0),
        vertex_node(elements.size(), -1) {
    // About one boundary vertex and two interior nodes per element, three edges per node.
    nodes.reserve(3 * elements.size());
    attached.reserve(3 * elements.size());
    folded_into.reserve(3 * elements.size());
    links.reserve(8 * elements.size());
    in_cell.reserve(3 * elements.size());
    // Filled and read in order: 4 KiB pages (huge_pages.hpp). The edges become the MedialAxis's branches.
    edges.reserve(4 * elements.size());
    sides.reserve(4 * elements.size());
    size_t bucket_count = 64;
    while (bucket_count < 4 * elements.size()) bucket_count *= 2;
    buckets.assign(bucket_count, -1);
    sites.reserve(el.size());
    for (int i = 0; i < static_cast<int>(el.size()); ++i) {
      sites.push_back(mat::siteOf(el[i]));
      mean_length += distance(el[i].start, el[i].end);
      if (el[i].kind == MatElement::Kind::Line) {
        index.insertSegment(i, el[i].start, el[i].end);
      } else {
        index.insert(i, elementBox(el[i]));
      }
    }
    mean_length /= std::max<size_t>(el.size(), 1);
    index.finish();
    for (int i = 0; i < static_cast<int>(el.size()); ++i) {
      if (i == 0 || el[i].loop != el[i - 1].loop) {
        loop_begin.resize(el[i].loop + 1, i);
        hole_point.resize(el[i].loop + 1, el[i].start);
        hole_extremes.resize(el[i].loop + 1, {el[i].start, el[i].start, el[i].start, el[i].start});
      }
      auto& x = hole_extremes[el[i].loop];
      const Vec2 p = el[i].start;
      if (p.x < x[0].x) x[0] = p;
      if (p.x > x[1].x) x[1] = p;
      if (p.y < x[2].y) x[2] = p;
      if (p.y > x[3].y) x[3] = p;
    }
    loop_begin.push_back(static_cast<int>(el.size()));
    hole_seen.assign(hole_point.size(), -1);
    if (!hasHoles()) return;
    least_hole_extent = std::numeric_limits<double>::infinity();
    for (size_t h = 1; h < hole_extremes.size(); ++h) {
      const auto& x = hole_extremes[h];
      least_hole_extent = std::min(least_hole_extent, std::max(x[1].x - x[0].x, x[3].y - x[2].y));
    }
    Box hb;
    for (size_t h = 1; h < hole_point.size(); ++h) hb.add(hole_point[h]);
    hole_points = BoxGrid(hb, hole_point.size());
    for (size_t h = 1; h < hole_point.size(); ++h) hole_points.insert(static_cast<int>(h), Box{hole_point[h], hole_point[h]});
    hole_points.finish();
  }

  static Box bounds(const std::vector<MatElement>& elements) {
    Box b;
    for (const auto& e : elements) {
      const Box eb = elementBox(e);
      b.add(eb.min);
      b.add(eb.max);
    }
    return b;
  }

  // One length decides everything: two points closer than this are one branch point, and an element
  // this close to a point's radius is at the point.
  double near() const { return mat::near(tol); }
  // An element joins a branch point beyond the three it was computed from only this close to its
  // radius: far below near(), as nearly co-circular elements are common (a vertex 1e-5 of the diagonal
  // away from another can have a fourth element within 1e-9 of its radius) and distinct vertices must
  // stay distinct; genuinely coincident ones (symmetric shapes) agree to rounding.
  double extra() const { return 1e-3 * near(); }
  // Two computed positions of one Voronoi vertex sharing three or more elements (see vertexSpread).
  double reach(double r) const { return mat::vertexSpread(r, tol); }

  size_t bucket(long long i, long long j) const {
    const unsigned long long h = static_cast<unsigned long long>(i) * 0x9E3779B97F4A7C15ULL ^
                                 static_cast<unsigned long long>(j) * 0xC2B2AE3D27D4EB4FULL;
    return (h ^ h >> 29) & (buckets.size() - 1);
  }

  int findNode(Vec2 x, int except) const {
    // The cells met by the box of half-width near() about x.
    const long long i0 = static_cast<long long>(std::floor((x.x - near()) / cell));
    const long long j0 = static_cast<long long>(std::floor((x.y - near()) / cell));
    const long long i1 = static_cast<long long>(std::floor((x.x + near()) / cell));
    const long long j1 = static_cast<long long>(std::floor((x.y + near()) / cell));
    for (long long i = i0; i <= i1; ++i) {
      for (long long j = j0; j <= j1; ++j) {
        for (int n = buckets[bucket(i, j)]; n >= 0; n = in_cell[n].next) {
          if (distance(in_cell[n].x, x) <= near() && n != except && folded_into[n] < 0) return n;
        }
      }
    }
    return -1;
  }

  // Adds node n, none of its edges attached yet.
  int addNode(Node n) {
    const int id = static_cast<int>(nodes.size());
    const long long i = static_cast<long long>(std::floor(n.x.x / cell));
    const long long j = static_cast<long long>(std::floor(n.x.y / cell));
    int& head = buckets[bucket(i, j)];
    in_cell.push_back({n.x, head});
    head = id;
    if (!n.boundary) {
      for (int e : n.elements) link(e, id);
    }
    attached.add(n.elements.size());
    folded_into.push_back(-1);
    nodes.push_back(std::move(n));
    indexSlots(id);
    return id;
  }

  // Node id's slot from element a to element b (see slotOf). A node of many elements (a regular
  // polygon's centre has one per side, and every branch arriving there looks its slot up) has its
  // elements' positions sorted in `wide_slots`, found in O(log k) instead of O(k).
  int slotAt(int id, int a, int b) const {
    const NodeElements& order = nodes[id].elements;
    if (order.size() <= kWideNode) return slotOf(order, a, b);
    return slotOf(order, wide_slots.at(id), a, b);
  }
  // Keeps wide_slots for node id, whose elements are new.
  void indexSlots(int id) {
    const NodeElements& order = nodes[id].elements;
    if (order.size() <= kWideNode) {
      wide_slots.erase(id);
      return;
    }
    wide_slots[id] = positionsOf(order);
  }
  // The (element, slot) pairs of an order, ascending.
  static std::vector<std::pair<int, int>> positionsOf(const NodeElements& order) {
    std::vector<std::pair<int, int>> positions;
    positions.reserve(order.size());
    for (int s = 0; s < static_cast<int>(order.size()); ++s) positions.push_back({order[s], s});
    std::sort(positions.begin(), positions.end());
    return positions;
  }
  // slotOf with the order's positions, in O(log k).
  static int slotOf(const NodeElements& order, const std::vector<std::pair<int, int>>& positions, int a, int b) {
    const int k = static_cast<int>(order.size());
    for (auto it = std::lower_bound(positions.begin(), positions.end(), std::pair{a, -1});
         it != positions.end() && it->first == a; ++it) {
      if (order[(it->second + 1) % k] == b) return it->second;
    }
    return -1;
  }

  static int slotOf(const NodeElements& order, int a, int b) {
    const int k = static_cast<int>(order.size());
    for (int s = 0; s < k; ++s) {
      if (order[s] == a && order[(s + 1) % k] == b) return s;
    }
    return -1;
  }

  // The elements of `more` not among `have`: in O((k + m) log k) where `have` is wide (a regular
  // polygon's centre merged with the elements of the nodes folded into it).
  static NodeElements notAmong(const NodeElements& have, const NodeElements& more) {
    NodeElements out;
    if (have.size() <= kWideNode) {
      for (int e : more) {
        if (std::find(have.begin(), have.end(), e) == have.end()) out.push_back(e);
      }
      return out;
    }
    std::vector<int> sorted(have.begin(), have.end());
    std::sort(sorted.begin(), sorted.end());
    for (int e : more) {
      if (!std::binary_search(sorted.begin(), sorted.end(), e)) out.push_back(e);
    }
    return out;
  }

  // Node `id`'s elements and those of `added` (none among them), counter-clockwise around it.
  NodeElements orderWith(int id, const NodeElements& added) const {
    const Node& n = nodes[id];
    std::vector<Foot> feet;
    for (int e : n.elements) feet.push_back(footOf(e, n.x));
    for (int e : added) feet.push_back(footOf(e, n.x));
    return orderFeet(feet);
  }

  // Whether node id has element e: by its positions where it is wide (see slotAt).
  bool hasElement(int id, int e) const {
    const NodeElements& order = nodes[id].elements;
    if (order.size() <= kWideNode) return std::find(order.begin(), order.end(), e) != order.end();
    const auto& positions = wide_slots.at(id);
    const auto it = std::lower_bound(positions.begin(), positions.end(), std::pair{e, -1});
    return it != positions.end() && it->first == e;
  }

  // Whether three of the elements `around` are node id's (two computed positions of one vertex have at
  // least the three it was computed from). O(log k) a look-up at a node of k: a regular polygon's
  // centre is compared with the three elements of each branch arriving there.
  bool shareThree(const NodeElements& around, int id) const {
    int common = 0;
    for (size_t i = 0; i < around.size() && common < 3; ++i) common += hasElement(id, around[i]);
    return common >= 3;
  }

  // An interior node within reach(r) of x at radius r sharing at least three of the elements `around`:
  // the same vertex computed from another triple.
  int sameVertex(Vec2 x, double r, const NodeElements& around, int except) const {
    if (around.size() < 3) return -1;
    // A node sharing three of the k elements has one of any k - 2 of them: the chains of all but the
    // two most linked are walked. One chain alone missed a vertex of four elements computed from the
    // other three (the 10⁶ bent star traced depth first: 1.35e-8 apart, just beyond near(), it became
    // two branch points, and the normal between them was traced twice).
    const int k = static_cast<int>(around.size());
    int most = 0, next_most = 1;
    if (link_count[around[next_most]] > link_count[around[most]]) std::swap(most, next_most);
    for (int i = 2; i < k; ++i) {
      const int c = link_count[around[i]];
      if (c > link_count[around[most]]) {
        next_most = most;
        most = i;
      } else if (c > link_count[around[next_most]]) {
        next_most = i;
      }
    }
    int best = -1;
    // The nodes near x, each looked at once: a node of many of the k elements is on all their chains.
    boost::container::small_vector<int, 8> looked;
    for (int i = 0; i < k; ++i) {
      if (i == most || i == next_most) continue;
      for (int l = first_link[around[i]]; l >= 0; l = links[l].next) {
        const int id = links[l].node;
        const Node& m = nodes[id];
        if (id == except || folded_into[id] >= 0 || distance(m.x, x) > reach(r) || std::abs(m.r - r) > reach(r)) {
          continue;
        }
        if (std::find(looked.begin(), looked.end(), id) != looked.end()) continue;
        looked.push_back(id);
        if (shareThree(around, id) && (best < 0 || distance(m.x, x) < distance(nodes[best].x, x))) best = id;
      }
    }
    return best;
  }

  // Gives interior node `id` the elements of its order and `more`, re-sorted around it; the branches
  // already attached keep their element pairs, and the new pairs become jobs. False when an attached
  // pair is no longer adjacent (the node's branches are inconsistent).
  bool merge(int id, const NodeElements& more) {
    Node& n = nodes[id];
    const NodeElements added = notAmong(n.elements, more);
    for (int e : added) link(e, id);
    const NodeElements order = orderWith(id, added);
    Attached now(order.size(), 0);
    const int k = static_cast<int>(n.elements.size());
    // A wide node's slots are looked up by position: a regular polygon's centre, merged with the
    // elements of many branches arriving there, would take O(k) for each of its k slots.
    const auto positions = order.size() > kWideNode ? positionsOf(order) : std::vector<std::pair<int, int>>();
    for (int s = 0; s < k; ++s) {
      if (!attached.get(id, s)) continue;
      const int a = n.elements[s], b = n.elements[(s + 1) % k];
      const int found = positions.empty() ? slotOf(order, a, b) : slotOf(order, positions, a, b);
      if (found < 0) return false;
      now[found] = 1;
    }
    n.elements = order;
    indexSlots(id);
    attached.assign(id, now);
    for (size_t s = 0; s < order.size(); ++s) {
      if (!now[s]) jobs.push_back({id, order[s], order[(s + 1) % order.size()]});
    }
    return true;
  }

  // Whether interior nodes a and b are two computed positions of one vertex: within reach of each
  // other and sharing three elements.
  bool oneVertex(int a, int b) const {
    const Node &m = nodes[a], &n = nodes[b];
    if (m.boundary || n.boundary) return false;
    const double spread = reach(std::max(m.r, n.r));
    return distance(m.x, n.x) <= spread && std::abs(m.r - n.r) <= spread && shareThree(m.elements, b);
  }

  // Folds node `from` into node `to`, two computed positions of one vertex whose element sets differ
  // by what the tolerance admits at each (a nearly degenerate vertex of four elements, say, one
  // position admitting the fourth and the other not): the branch between them, along which the
  // tracing went from one to the other, has no length. `to` gets the elements of both and the branches
  // already traced at `from`; `from`'s remaining pairs are then diagonals of the vertex, with no
  // branch. False where the branches of the two do not fit together.
  bool fold(int from, int to) {
    if (!merge(to, nodes[from].elements)) return false;
    const NodeElements& order = nodes[from].elements;
    const int k = static_cast<int>(order.size());
    for (int s = 0; s < k; ++s) {
      if (!attached.get(from, s)) continue;
      const int slot = slotAt(to, order[s], order[(s + 1) % k]);
      if (slot < 0 || attached.get(to, slot)) return false;
      attached.set(to, slot);
    }
    folded_into[from] = to;
    return true;
  }

  // Removes the folded nodes, their branches' ends going to the nodes they were folded into.
  void compact() {
    if (std::none_of(folded_into.begin(), folded_into.end(), [](int f) { return f >= 0; })) return;
    std::vector<int> index(nodes.size(), -1);
    int kept = 0;
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (folded_into[i] >= 0) continue;
      index[i] = kept;
      if (static_cast<int>(i) != kept) nodes[kept] = std::move(nodes[i]);
      ++kept;
    }
    nodes.resize(kept);
    auto resolve = [&](int i) {
      while (folded_into[i] >= 0) i = folded_into[i];
      return index[i];
    };
    for (MaBranch& b : edges) {
      b.start = resolve(b.start);
      b.end = resolve(b.end);
    }
    for (int& v : vertex_node) {
      if (v >= 0) v = resolve(v);
    }
  }

  // Elements at distance r from x, counter-clockwise by the direction of their nearest points; elements
  // sharing a nearest point (a vertex) follow the loop order, as seen from inside the material.
  struct Foot {
    int e;
    double angle;  // of q - x: a pseudoAngle
    Vec2 q;
  };
  mutable std::vector<Foot> around_feet;  // aroundPoint's, reused (an allocation per branch point otherwise)
  // Element e is at distance r from x as itself: its nearest point at distance r, and for a line or arc
  // the foot of the perpendicular on its supporting curve at that point (up to near()). A segment whose
  // nearest point is its end point counts only on its normal there: off the normal, the nearer element
  // is the vertex (a reflex vertex of its own, or the neighbour across a convex one). Comparing
  // distances alone would admit the neighbour of a nearly flat reflex vertex at the vertex's branch
  // points, r (1 - cos θ) being below any tolerance for a small turn θ.
  // `foot_slack` is how far beyond the element's end its foot may be: near() for an intruder found as
  // an equidistant point of g itself; far less for the other elements gathered at a branch point,
  // which would otherwise join a nearby vertex reached along a branch nearly parallel to their normal.
  bool atDistance(int e, Vec2 x, double r, double slack, double foot_slack) const {
    const Vec2 q = closestPoint(el[e], x);
    if (std::abs(distance(q, x) - r) > slack) return false;
    return footAt(e, x, q, foot_slack);
  }

  // Whether the foot of x on element e's line or circle lies within foot_slack of q, e's nearest point
  // to x: on the element, up to that slack. A reflex vertex is its own foot; at an arc's centre every
  // point of the arc is a foot.
  bool footAt(int e, Vec2 x, Vec2 q, double foot_slack) const {
    if (el[e].kind == MatElement::Kind::ReflexVertex) return true;
    const Site& s = sites[e];
    if (s.kind == Site::Kind::Circle && distance(x, s.p) <= near()) return true;
    const Vec2 foot = s.kind == Site::Kind::Line
                          ? x - s.n * s.dist(x)
                          : s.p + s.radius * (x - s.p) / std::max(distance(x, s.p), 1e-300);
    return distance(foot, q) <= foot_slack;
  }

  Foot footOf(int e, Vec2 x) const {
    const Vec2 q = closestPoint(el[e], x);
    return {e, pseudoAngle(q - x), q};
  }

  // A stand-in for atan2(v.y, v.x) where only the order of directions matters: in (-2, 2], increasing
  // with the angle over (-π, π] (0 for the zero vector, as atan2), and cheaper (atan2 took 3.4 % of the
  // instructions on the 10⁴ square plate; with this, 381.1 M -> 375.3 M in all).
  static double pseudoAngle(Vec2 v) {
    const double l1 = std::abs(v.x) + std::abs(v.y);
    if (l1 == 0) return 0.0;
    const double p = v.x / l1;
    return v.y < 0 ? p - 1 : 1 - p;
  }

  // Whether x lies within near() of the locus where element e is as far as each of `others`: the
  // difference of their distances over the difference of their gradients (the unit vectors from their
  // nearest points). Two elements meeting at a nearly flat joint differ in distance by almost nothing
  // far off their bisector; elements of a genuinely degenerate vertex come from other directions.
  // Up to the rounding of the distances: a reflex vertex and the arc leaving it share their nearest
  // point, computed apart to 1e-13, where the gradients differ by nothing (DejaVuSans U+03C6).
  bool onLocus(int e, Vec2 x, std::initializer_list<int> others) const {
    const Vec2 qe = closestPoint(el[e], x);
    const double de = distance(qe, x);
    if (de == 0) return true;
    for (int f : others) {
      if (f < 0) continue;
      const Vec2 qf = closestPoint(el[f], x);
      const double df = distance(qf, x);
      if (df == 0) continue;
      const double gap = norm((x - qe) / de - (x - qf) / df);
      const double rounding =
          16 * std::numeric_limits<double>::epsilon() * (de + std::max(std::abs(x.x), std::abs(x.y)));
      if (std::abs(de - df) > near() * gap + rounding) return false;
    }
    return true;
  }

  // The elements at x (distance r) and a, b and c, counter-clockwise about x. Where the last end disc
  // searched (inward) holds the disc of radius r + extra() about x, beyond which none is at x, its
  // elements are those looked at instead of the grid's about x again (the end of a branch is usually
  // where its last piece ended, computed again to rounding).
  NodeElements aroundPoint(Vec2 x, double r, int a, int b, int c) const {
    std::vector<Foot>& feet = around_feet;
    feet.clear();
    auto look = [&](int e) {
      if (e == a || e == b || e == c || (atDistance(e, x, r, extra(), extra()) && onLocus(e, x, {a, b, c}))) {
        feet.push_back(footOf(e, x));
      }
      return true;
    };
    if (distance(x, inward_centre) + r + extra() <= inward_radius) {
      for (int e : inward) look(e);
    } else {
      index.queryDisc(x, r + near(), look);
    }
    for (int e : {a, b, c}) {
      if (e >= 0 && std::none_of(feet.begin(), feet.end(), [&](const Foot& f) { return f.e == e; })) {
        feet.push_back(footOf(e, x));
      }
    }
    return orderFeet(feet);
  }

  // Counter-clockwise by angle; a run of feet at one shared nearest point (a vertex) in loop order, the
  // run kept whole across the angle cut at ±π. Re-orders `feet`.
  NodeElements orderFeet(std::vector<Foot>& feet) const {
    std::sort(feet.begin(), feet.end(), [](const Foot& f, const Foot& g) { return f.angle < g.angle; });
    for (size_t i = 0; i < feet.size(); ++i) {
      if (distance(feet[i].q, feet[(i + feet.size() - 1) % feet.size()].q) > near()) {
        std::rotate(feet.begin(), feet.begin() + i, feet.end());
        break;
      }
    }
    NodeElements out;
    out.reserve(feet.size());
    auto inRun = [&](size_t i, size_t j, int e) {
      for (size_t k = i; k < j; ++k) {
        if (feet[k].e == e) return true;
      }
      return false;
    };
    for (size_t i = 0; i < feet.size();) {
      size_t j = i + 1;
      while (j < feet.size() && distance(feet[j].q, feet[i].q) <= near()) ++j;
      const size_t begin = out.size();
      for (size_t k = i; k < j; ++k) out.push_back(feet[k].e);
      if (j - i > 1) {
        // The chain starts at the element whose predecessor is not in the run; where the run is a
        // whole loop (two half circles) at the one ending at the shared point.
        int head = -1;
        for (size_t k = i; k < j; ++k) {
          if (!inRun(i, j, el[feet[k].e].prev)) head = feet[k].e;
        }
        if (head < 0) {
          head = feet[i].e;
          for (size_t k = i; k < j; ++k) {
            if (distance(el[feet[k].e].end, feet[i].q) < distance(el[head].end, feet[i].q)) head = feet[k].e;
          }
        }
        // The run in chain order from the head, where the chain takes in all of it.
        size_t length = 1;
        for (int e = el[head].next; length < j - i && inRun(i, j, e); e = el[e].next) ++length;
        if (length == j - i) {
          int e = head;
          for (size_t k = begin; k < out.size(); ++k, e = el[e].next) out[k] = e;
        }
      }
      i = j;
    }
    return out;
  }

  // A direction of travel along bisector b at x: +1 or -1 in its parameter.
  static Vec2 tangentAt(const mat::Bisector& b, double t) {
    if (b.curve.kind == MaCurve::Kind::Line) return b.curve.direction;
    const double d = 1e-7;
    const Vec2 v = b.curve.at(t + d) - b.curve.at(t - d);
    return v / norm(v);
  }

  // Parameter step from t0 to t1 in the travel direction (conics: angles, wrapped to one turn).
  static double step(const mat::Bisector& b, double t0, double t1, int dir) {
    if (b.curve.kind == MaCurve::Kind::Line) return (t1 - t0) * dir;
    double d = (t1 - t0) * dir;
    d = std::fmod(d, 2 * kPi);
    if (d < 0) d += 2 * kPi;
    return d;
  }

  // The largest parameter step from t0 in direction dir that stays on the finite curve: up to the
  // nearer asymptote of a parabola or hyperbola (where ρ's denominator vanishes; beyond it the polar
  // form runs over the other sheet), a full turn of an ellipse or circle, and for lines twice the
  // diagonal (no branch inside the shape is longer).
  double maxStep(const mat::Bisector& b, double t0, int dir) const {
    const MaCurve& c = b.curve;
    if (c.kind == MaCurve::Kind::Line) return 2 * diag;
    if (c.kind == MaCurve::Kind::Ellipse || c.kind == MaCurve::Kind::Circle) return 2 * kPi;
    const double phi = std::acos(std::clamp(-c.den0 / c.den1, -1.0, 1.0));
    return std::min(step(b, t0, c.axis + phi, dir), step(b, t0, c.axis - phi, dir));
  }

  // Squared distance from element g to p, for the cheap test of whether it can meet a disc.
  double squaredDistance(int g, Vec2 p) const {
    const MatElement& e = el[g];
    if (e.kind == MatElement::Kind::Arc) {
      const double d = distanceTo(e, p);
      return d * d;
    }
    const Vec2 q = e.kind == MatElement::Kind::Line ? closestOnSegment(p, e.start, e.end) : e.center;
    return dot(p - q, p - q);
  }

  // The least and the largest radius on the piece of bisector b from t0 to t1: r is linear in t, or
  // constant + slope·sqrt(base² + t²) (extreme at t = 0), or constant + slope·ρ (ρ monotone between the
  // angles axis + kπ).
  static std::pair<double, double> radiusRange(const mat::Bisector& b, double t0, double t1) {
    const double lo = std::min(t0, t1), hi = std::max(t0, t1);
    double least = std::numeric_limits<double>::infinity(), largest = -least;
    auto add = [&](double t) {
      least = std::min(least, b.r(b.curve, t));
      largest = std::max(largest, b.r(b.curve, t));
    };
    add(t0);
    add(t1);
    if (b.r.of == RadiusFunction::Of::Hypot && lo < 0 && hi > 0) add(0.0);
    if (b.r.of == RadiusFunction::Of::Rho && b.curve.den1 != 0) {
      for (double k = std::floor((lo - b.curve.axis) / kPi) + 1; b.curve.axis + k * kPi < hi; ++k) {
        add(b.curve.axis + k * kPi);
      }
    }
    return {least, largest};
  }

  // Whether the piece of bisector b ending at tb ends where the branch's end has been found, at a known
  // interior node with the branch's elements `right` and `left` adjacent as it arrives: that node's
  // disc was searched when the node was made and holds no element nearer than its radius, so nothing
  // reaches through it into the piece's discs, and its own elements, on its rim, end the branch there
  // (a branch between two of them arriving from elsewhere would not have them adjacent). Its disc is
  // not searched again: at a regular polygon's centre it holds every side, and each of the n branches
  // arriving there solved all n (0.66 / 2.40 / 9.85 s for n = 1,000 / 2,000 / 4,000; 0.08 / 0.13 / 0.17
  // s without). The node is the one within near() of the end or else another computed position of the
  // vertex of the two and `third`, the element that gave the end (vertexOfThree): at the centre of a
  // regular 10⁵-gon the end's radius was 2.3e-8 off that of the node 2.26e-8 away (near() 2.26e-8),
  // and 28,501 branches searched discs there.
  bool knownEnd(const mat::Bisector& b, double tb, int right, int left, int from, double t_end,
                int third) const {
    const Vec2 pe = b.curve.at(tb);
    if (distance(b.curve.at(t_end), pe) > near()) return false;
    const double r = b.r(b.curve, tb);
    const int id = findNode(pe, from);
    if (id >= 0 && !nodes[id].boundary && std::abs(nodes[id].r - r) <= near() && slotAt(id, left, right) >= 0) {
      return true;
    }
    return vertexOfThree(pe, r, right, left, third, from) >= 0;
  }

  // An interior node at another computed position of the vertex of elements `right`, `left` and
  // `third` (sameVertex: within reach(r) of x, sharing the three) with `right` and `left` adjacent there,
  // or -1. The vertex of a near-regular polygon's centre, computed from three consecutive sides, lies
  // farther from the node than near() as n grows (the circumcentre of three nearly collinear points:
  // beyond it from n ≈ 5·10⁴ on the unit circle), and each branch arriving there would search its
  // disc, holding every side.
  int vertexOfThree(Vec2 x, double r, int right, int left, int third, int except) const {
    if (third < 0) return -1;
    const int id = sameVertex(x, r, NodeElements{right, left, third}, except);
    return id >= 0 && slotAt(id, left, right) >= 0 ? id : -1;
  }

  // Solves the elements that may end the branch on bisector b from ta to tb (see trace): those reaching
  // into the disc at tb, the elements following them along their loops while near the piece, and every
  // element of each hole (other than the loops of `right` and `left`, which never lie between them)
  // with its point and its extreme points all near the piece (it lies wholly in the piece's region).
  // Near: within the capsule of the largest radius about a straight piece, or the disc about a curved
  // piece's midpoint wide enough to hold all its discs.
  // `from` is the branch's start node; endFound gives the parameter of the end found so far (tb where
  // there is none: `found` says whether there is), endElement the element that gave it (-1: none).
  template <class Solve, class End, class Found, class EndElement>
  void searchPiece(const mat::Bisector& b, double ta, double tb, int dir, int right, int left, int from,
                   Solve& solveOnce, End& endFound, Found& found, EndElement& endElement) {
    const bool straight = b.curve.kind == MaCurve::Kind::Line;
    // The disc at the end: its elements are solved, and the loops through it walked from them below.
    // Where an end turns up within the piece, the piece is cut there and its (smaller) end disc
    // searched again: the walks then start from the elements about the end instead of all those an
    // overshooting disc takes in.
    // The elements not solved yet are solved deepest in the disc first, and the piece is cut as soon
    // as an end turns up: those of a crowded disc that stay outside the smaller one need no solving.
    for (;;) {
      inward.clear();
      pending.clear();
      const Vec2 pe = b.curve.at(tb);
      if (found() && knownEnd(b, tb, right, left, from, endFound(), endElement())) {
        inward_radius = -1.0;  // (aroundPoint: no disc searched)
        break;
      }
      const double radius = std::max(b.r(b.curve, tb), 0.0) + near();
      inward_centre = pe;
      inward_radius = radius;
      index.queryDisc(pe, radius, [&](int g) {
        const double d2 = squaredDistance(g, pe);
        if (d2 > radius * radius) return true;
        if (tested[g] != trace_count) pending.push_back({d2, g});
        // The loops of the two elements themselves leave the region at their far ends, so they come
        // back in only through the disc, as elements of their own.
        if (g != right && g != left) inward.push_back(g);
        return true;
      });
      // Many elements are popped from a heap, not sorted: an overshooting disc can take in hundreds
      // of a nearly co-circular rim, and the first one solved usually cuts the piece (measured on a
      // star of 10⁵ spikes about such a core: 9.0 M elements pending in discs of more than 64, 2,313
      // solved). A few are sorted, as most of them are solved (a heap for all cost the plates 0.7 to 2 %
      // more instructions).
      const bool crowded = pending.size() > 8;
      auto deeper = [](const std::pair<double, int>& a, const std::pair<double, int>& b) { return a > b; };
      if (crowded) {
        std::make_heap(pending.begin(), pending.end(), deeper);
      } else {
        std::sort(pending.begin(), pending.end());
      }
      bool cut = false;
      for (size_t k = 0; k < pending.size() && !cut; ++k) {
        if (crowded) std::pop_heap(pending.begin(), pending.end() - k, deeper);
        solveOnce(crowded ? pending[pending.size() - 1 - k].second : pending[k].second);
        cut = (endFound() - tb) * dir < 0;
      }
      if (!cut) break;
      tb = endFound();
    }
    const Vec2 pa = b.curve.at(ta), pb = b.curve.at(tb);
    const double tm = (ta + tb) / 2;
    const Vec2 pm = b.curve.at(tm);
    // On a straight piece with r convex in t (linear, or the hypot of two points' bisector), every disc
    // lies inside the disc of the radius interpolated between the ends, so all of them inside the
    // hull of the two end discs. Where r falls or rises steeply along the piece (a branch running from
    // the boundary into a wide core), that is far less than the capsule of the largest radius, whose
    // walks would follow the loops round much of the core's rim (measured on a star of 10⁴ spikes
    // about a nearly co-circular core: 85 branches walked 155,491 elements, 27 % of all instructions).
    const bool convex = straight && (b.r.of == RadiusFunction::Of::T || b.r.slope >= 0);
    const double ra = convex ? std::max(b.r(b.curve, ta), 0.0) + near() : 0.0;
    const double rb = convex ? std::max(b.r(b.curve, tb), 0.0) + near() : 0.0;
    const bool hulled = convex && ra != rb;  // else the hull is the capsule
    double reach_of_piece = 0.0;
    if (convex) {
      reach_of_piece = std::max(ra, rb);
    } else if (straight) {
      reach_of_piece = std::max(radiusRange(b, ta, tb).second, 0.0) + near();
    } else {
      // A point at arc length l from the midpoint has its disc inside the disc of radius r(tm) + 2 l.
      const double half = std::max(lengthBound(b.curve, ta, tm), lengthBound(b.curve, tm, tb));
      reach_of_piece = std::max(b.r(b.curve, tm), 0.0) + 2 * half + near();
    }
    const double r2 = reach_of_piece * reach_of_piece;
    const Vec2 lo{std::min(pa.x, pb.x), std::min(pa.y, pb.y)}, hi{std::max(pa.x, pb.x), std::max(pa.y, pb.y)};
    std::optional<DiscHull> hull;  // built for the first element the box test does not rule out
    auto inHull = [&]() -> const DiscHull& {
      if (!hull) hull.emplace(pa, ra, pb, rb);
      return *hull;
    };
    auto nearPiece = [&](int g) {
      if (!straight) return squaredDistance(g, pm) <= r2;
      // Most walks end at an element whose box alone is too far.
      if (el[g].kind != MatElement::Kind::Arc) {
        const Vec2 a = el[g].start, b = el[g].end;
        const double dx = std::max({std::min(a.x, b.x) - hi.x, lo.x - std::max(a.x, b.x), 0.0});
        const double dy = std::max({std::min(a.y, b.y) - hi.y, lo.y - std::max(a.y, b.y), 0.0});
        if (dx * dx + dy * dy > r2) return false;
      }
      if (hulled && el[g].kind == MatElement::Kind::Line) return inHull().meetsSegment(el[g].start, el[g].end);
      if (hulled && el[g].kind == MatElement::Kind::ReflexVertex) return inHull().containsPoint(el[g].center);
      return squaredDistanceToSegment(g, pa, pb) <= r2;
    };
    auto walk = [&](int g) {
      for (const bool forward : {false, true}) {
        for (int h = forward ? el[g].next : el[g].prev; h != right && h != left && walked[h] != trace_count;
             h = forward ? el[h].next : el[h].prev) {
          if (!nearPiece(h)) break;
          walked[h] = trace_count;
          solveOnce(h);
        }
      }
    };
    for (int g : inward) {
      if (walked[g] == trace_count) continue;
      walked[g] = trace_count;
      walk(g);
    }
    // No hole fits in a region narrower than the smallest of them.
    if (!hasHoles() || (straight ? distance(pa, pb) : 0.0) + 2 * reach_of_piece < least_hole_extent) return;
    auto visit = [&](int h) {
      if (h == el[right].loop || h == el[left].loop || hole_seen[h] == trace_count) return;
      hole_seen[h] = trace_count;
      for (int g = loop_begin[h]; g < loop_begin[h + 1]; ++g) solveOnce(g);
    };
    auto nearPoint = [&](Vec2 p) {
      const Vec2 q = straight ? closestOnSegment(p, pa, pb) : pm;
      return dot(p - q, p - q) <= r2 && (!hulled || inHull().containsPoint(p));
    };
    auto test = [&](int h) {
      const auto& x = hole_extremes[h];
      if (nearPoint(hole_point[h]) && nearPoint(x[0]) && nearPoint(x[1]) && nearPoint(x[2]) && nearPoint(x[3])) {
        visit(h);
      }
      return true;
    };
    if (straight) {
      hole_points.queryCapsule(pa, pb, reach_of_piece, test);
    } else {
      hole_points.queryDisc(pm, reach_of_piece, test);
    }
  }

  // A lower bound of the squared distance from element g to the segment [a, b]: exact for lines and
  // reflex vertices; for an arc, that of its whole circle.
  double squaredDistanceToSegment(int g, Vec2 a, Vec2 b) const {
    const MatElement& e = el[g];
    if (e.kind == MatElement::Kind::Arc) {
      const double d = std::max(distanceToSegment(e.center, a, b) - e.radius, 0.0);
      return d * d;
    }
    auto d2 = [](Vec2 p, Vec2 q0, Vec2 q1) {
      const Vec2 q = closestOnSegment(p, q0, q1);
      return dot(p - q, p - q);
    };
    if (e.kind == MatElement::Kind::ReflexVertex) return d2(e.center, a, b);
    // Two segments are apart by the distance of one's end point to the other, unless they cross.
    if (orient(a, b, e.start) * orient(a, b, e.end) < 0 &&
        orient(e.start, e.end, a) * orient(e.start, e.end, b) < 0) {
      return 0.0;
    }
    return std::min({d2(e.start, a, b), d2(e.end, a, b), d2(a, e.start, e.end), d2(b, e.start, e.end)});
  }

  // An upper bound of the length of the curve from t0 to t1: |t1 - t0| on a line; on a conic, where ρ
  // is monotone (between the angles axis + kπ), the radial plus the angular travel, |Δρ| + max ρ |Δθ|.
  static double lengthBound(const MaCurve& c, double t0, double t1) {
    if (c.kind == MaCurve::Kind::Line) return std::abs(t1 - t0);
    const double lo = std::min(t0, t1), hi = std::max(t0, t1);
    double total = 0.0, a = lo;
    auto add = [&](double b) {
      const double ra = c.rho(a), rb = c.rho(b);
      total += std::abs(rb - ra) + std::max(ra, rb) * (b - a);
      a = b;
    };
    if (c.den1 != 0) {
      for (double k = std::floor((lo - c.axis) / kPi) + 1; c.axis + k * kPi < hi; ++k) add(c.axis + k * kPi);
    }
    add(hi);
    return std::isfinite(total) ? total : std::numeric_limits<double>::infinity();
  }

  // The element of neighbours `right` and `left` that ends at their joint, or -1 where they do not
  // meet at a joint of their own (one of them a reflex vertex, or not neighbours).
  int jointEnd(int right, int left) const {
    if (el[right].kind == MatElement::Kind::ReflexVertex || el[left].kind == MatElement::Kind::ReflexVertex) {
      return -1;
    }
    if (el[right].next == left) return right;
    return el[left].next == right ? left : -1;
  }

  // Whether the convex joint of neighbours `right` and `left` (one of them an arc) is so nearly flat
  // that the normal there of the one bending more (touchingSite) is their bisector to the tolerance
  // all across the shape. Along it, at t from the joint and for a turn θ, the other element's distance
  // is t less about t θ² / 2, and for a convex arc of radius ρ > t less t² θ² / (2 (ρ - t)) besides
  // (a convex `ref` ends the branch at its centre: t ≤ its radius). The exact conic of two nearly
  // tangent circles is too ill-conditioned to trace (its focal parameter cancels to nothing).
  bool nearlyFlat(int right, int left) const {
    const int p = jointEnd(right, left);
    if (p < 0 || (el[right].kind == MatElement::Kind::Line && el[left].kind == MatElement::Kind::Line)) return false;
    const double theta = std::abs(mat::jointTurn(el[p], el[el[p].next]));
    const Site& ref = mat::touchingSite(sites[right], sites[left]);
    const Site& other = &ref == &sites[right] ? sites[left] : sites[right];
    auto convex = [](const Site& c) { return c.kind == Site::Kind::Circle && c.sigma < 0; };
    const double t = convex(ref) ? std::min(diag, ref.radius) : diag;
    double off = t * theta * theta / 2;
    if (convex(other)) {
      if (other.radius <= t) return false;
      off += t * t * theta * theta / (2 * (other.radius - t));
    }
    return off <= tol;
  }

  // The bisector carrying the branch between elements right and left. At a flat joint it is the
  // normal there of the one bending more (touchingSite; r = the distance to the joint); from a convex
  // vertex of two lines the angle bisector through the vertex itself, its direction from the sum of
  // the normals, which stays exact where the lines are nearly parallel and their computed
  // intersection would be far off.
  mat::Bisector branchBisector(int right, int left, const Vec2* joint, const Vec2* vertex) const {
    if (joint) {
      mat::Bisector b;
      b.curve.kind = MaCurve::Kind::Line;
      b.curve.origin = *joint;
      b.curve.direction = mat::normalAt(mat::touchingSite(sites[right], sites[left]), *joint);
      b.r = {RadiusFunction::Of::T, 0.0, 1.0, 0.0};
      b.ok = true;
      return b;
    }
    const Site &a = sites[right], &c = sites[left];
    if (vertex && a.kind == Site::Kind::Line && c.kind == Site::Kind::Line) {
      const Vec2 sum = a.n + c.n, diff = perpLeft(a.n - c.n);
      Vec2 d = norm(sum) >= norm(diff) ? sum / norm(sum) : diff / norm(diff);
      if (dot(a.n, d) < 0) d = -d;
      mat::Bisector b;
      b.curve.kind = MaCurve::Kind::Line;
      b.curve.origin = *vertex;
      b.curve.direction = d;
      b.r = {RadiusFunction::Of::T, 0.0, dot(a.n, d), 0.0};
      b.ok = true;
      return b;
    }
    // The conic about the centre nearer the branch (focusSite): a branch of a convex arc ends at its
    // centre at the latest, where a thin conic (nearly tangent circles) wraps round its focus, and
    // polar coordinates about the other focus would lose there what the cosine keeps of its angle;
    // about the far centre of a nearly straight arc, r would lose digits as its radius squared.
    const bool swap = a.circular() && c.circular() && &mat::focusSite(a, c, diag) == &c;
    mat::Bisector b = swap ? mat::bisector(c, a, tol) : mat::bisector(a, c, tol);
    // Sites touching within the tolerance give the normal at their touching point; from a vertex the
    // elements share, that point is the vertex (a nearly tangent arc would put it a little off), and
    // the normal there the one that stays their bisector (touchingSite).
    if (vertex && touching(b)) {
      b.curve.origin = *vertex;
      b.curve.direction = mat::normalAt(mat::touchingSite(a, c), *vertex);
    }
    return b;
  }

  // Whether a bisector is the normal line at a point of both sites' curves (r = t from there).
  static bool touching(const mat::Bisector& b) {
    return b.ok && b.curve.kind == MaCurve::Kind::Line && b.r.of == RadiusFunction::Of::T && b.r.constant == 0.0 &&
           b.r.slope == 1.0;
  }

  bool equidistantFrom(int e, Vec2 x, double r, double slack) const {
    return std::abs(distanceTo(el[e], x) - r) <= slack;
  }

  // The most pieces a branch is traced in (see trace) before it is an error.
  static constexpr int kMaxPieces = 1 << 12;

  // Traces the branch of node `from`'s pair at `slot` (its elements `right` and `left`) to its end
  // node; on failure sets `error`.
  void trace(int from, int slot) {
    Node& n = nodes[from];
    const int k = static_cast<int>(n.elements.size());
    const int right = n.elements[slot], left = n.elements[(slot + 1) % k];
    const Vec2 x0 = n.x;
    Vec2 joint;
    bool flat = mat::flatJoint(el, right, left, x0, &joint);
    if (!flat && n.boundary && nearlyFlat(right, left)) {
      flat = true;
      joint = x0;
    }
    const mat::Bisector bis = branchBisector(right, left, flat ? &joint : nullptr, n.boundary ? &x0 : nullptr);
    // Two elements of a joint touching within the tolerance (nearly tangent circles) have that normal
    // for their bisector too: their branch is traced as from a flat joint.
    if (!flat && n.boundary && jointEnd(right, left) >= 0 && touching(bis)) {
      flat = true;
      joint = x0;
    }
    if (!bis.ok) {
      return fail("no bisector of elements " + std::to_string(right) + " and " + std::to_string(left), x0);
    }
    const double t0 = bis.curve.param(x0);
    // Leave x0 into the angular sector from the right element's nearest point to the left one's.
    int dir = 1;
    {
      const Vec2 qa = closestPoint(el[right], x0), qb = closestPoint(el[left], x0);
      const Vec2 d = tangentAt(bis, t0);
      if (n.boundary) {
        // From a boundary vertex into the material: the radius grows.
        const double dt = bis.curve.kind == MaCurve::Kind::Line ? 1e-6 * diag : 1e-6;
        dir = bis.r(bis.curve, t0 + dt) > bis.r(bis.curve, t0 - dt) ? 1 : -1;
      } else if (distance(qa, qb) <= near()) {
        // Two elements sharing their nearest point (a vertex): the branch runs down to it.
        dir = dot(d, qa - x0) >= 0 ? 1 : -1;
      } else {
        // Pseudo-angles keep the cyclic order of the directions, which is all this needs (a turn is 4).
        const double aa = pseudoAngle(qa - x0);
        double sector = pseudoAngle(qb - x0) - aa;
        if (sector <= 0) sector += 4;
        double ad = pseudoAngle(d) - aa;
        if (ad < 0) ad += 4;
        dir = ad < sector ? 1 : -1;
      }
    }
    const double slack = near();
    const double s_max = maxStep(bis, t0, dir);
    double best = std::numeric_limits<double>::infinity();
    Vec2 bx;
    double br = 0;
    int bg = -1;
    // `itself`: the point is equidistant from g's own line or circle, which counts only where its
    // foot lies on the element (elsewhere the element's nearest point is an end point, found by the
    // end point's own solutions when it is not a reflex vertex element).
    // Elements not at the start node that are as near as its own at the start: they belong to it.
    NodeElements joins;
    auto join = [&](int g) {
      if (std::find(joins.begin(), joins.end(), g) == joins.end()) joins.push_back(g);
    };
    auto consider = [&](Vec2 x, double r, int g, bool itself) {
      if (!(r >= -slack)) return;
      const auto& at_start = nodes[from].elements;
      auto own = [&] { return std::find(at_start.begin(), at_start.end(), g) != at_start.end(); };
      auto equidistant = [&] {
        return equidistantFrom(right, x, r, slack) && equidistantFrom(left, x, r, slack) &&
               (g < 0 || (itself ? atDistance(g, x, r, near(), near()) : equidistantFrom(g, x, r, slack)));
      };
      const double s = step(bis, t0, bis.curve.param(x), dir);
      // On a line the parameter is the arc length: only a step this short can be at the start.
      const bool near_start = (bis.curve.kind != MaCurve::Kind::Line || s <= near()) && distance(x, x0) <= near();
      if (near_start) {
        // The start vertex itself, found again; with an element it lacks, that element is at it too
        // (its distance there differing from the others' by more than aroundPoint admits): the vertex
        // gets it before any branch leaves it between the wrong elements. Found within near() of the
        // start, as a branch arriving there would be (findNode), its distance at the start is within
        // twice that (r is 1-Lipschitz): with near() alone, a vertex 1.04e-8 away whose element was
        // 1.19e-8 off the start's radius (tol 1.4e-9) was taken as the start by the branch arriving
        // later, but not joined to it before (the 10⁶ polygon plate's failure at two tolerances). As
        // itself only, its foot on it as strictly as aroundPoint takes it (an element whose nearest
        // point is a vertex of the node's is not at the node).
        if (g >= 0 && !n.boundary && !own() && atDistance(g, x0, n.r, 2 * near(), extra()) &&
            onLocus(g, x0, {right, left})) {
          if (equidistant()) join(g);
          return;
        }
        // Not at the start but as itself just ahead, less than near() on: the branch ends there. A
        // nearly flat reflex vertex's region is a wedge narrower than near() so close to it, and a
        // branch from the normal of one of its lines crosses it to the other's in a few 1e-9 (the
        // other line's nearest point to the start is the vertex, so it is not at the start): dropped,
        // the branch ran on through that line's region (found tracing depth first, on a star).
        // Closer than near() to the start, it is also taken as an element of the start where it falls
        // between `right` and `left` there (see joins below), as two positions closer than near() are one
        // branch point: of two exact vertices 9e-9 apart on the star of 10⁴ segments (where two normals
        // of a reflex vertex turning by 2.8e-4 cross a parabola), and of a grid of square holes moved by
        // 1e-10, whose crossings then failed at the first tolerance when traced from inside.
        const bool ahead = bis.curve.kind == MaCurve::Kind::Line ? s > 0 : s > 0 && s < kPi;
        if (!(g >= 0 && itself && !n.boundary && !own() && ahead)) return;
        if (equidistant()) join(g);
      }
      if (!(s > 0) || s > s_max || s >= best) return;
      // Another computed position of the start vertex itself (see reach), unless it is a vertex of
      // its own already (a cluster of nearly co-circular elements split into several).
      if (distance(x, x0) <= reach(nodes[from].r) && own() && findNode(x, from) < 0) return;
      if (!equidistant()) return;
      best = s;
      bx = x;
      br = r;
      bg = g;
    };
    std::array<mat::Equidistant, 4> sol;
    // Along the normal of a line at a reflex vertex, the vertex's other line is as near as the vertex
    // everywhere (through their shared end point) but never as itself: it cannot end the branch.
    int across = -1;
    for (const auto& [v, e] : {std::pair{left, right}, std::pair{right, left}}) {
      if (el[v].kind != MatElement::Kind::ReflexVertex) continue;
      if (el[v].next == e) across = el[v].prev;
      if (el[v].prev == e) across = el[v].next;
    }
    auto solve = [&](int g) {
      if (g == left || g == right || g == across) return;
      // Along the normal at a flat joint the two sites agree everywhere near it (arcs of one circle,
      // tangent circles, collinear lines): the branch is the normal there of the one bending more, so
      // the solves pair that site with the joint point, which stands in for the other.
      const Site& first = flat ? mat::touchingSite(sites[right], sites[left]) : sites[right];
      const Site other = flat ? Site::point(joint) : sites[left];
      int m = mat::equidistant(first, other, sites[g], tol, sol, &bis);
      for (int i = 0; i < m; ++i) consider(sol[i].x, sol[i].r, g, true);
      if (el[g].kind == MatElement::Kind::ReflexVertex) return;
      // Its end points, where they are not reflex vertices (elements of their own).
      for (Vec2 w : {el[g].start, el[g].end}) {
        const bool reflex_start = el[el[g].prev].kind == MatElement::Kind::ReflexVertex && w == el[g].start;
        const bool reflex_end = el[el[g].next].kind == MatElement::Kind::ReflexVertex && w == el[g].end;
        if (reflex_start || reflex_end) continue;
        m = mat::equidistant(first, other, Site::point(w), tol, sol, &bis);
        for (int i = 0; i < m; ++i) consider(sol[i].x, sol[i].r, g, false);
      }
    };
    // The branch may run down to the boundary vertex where its two elements meet (r = 0 there).
    for (Vec2 w : {el[left].start, el[left].end}) {
      if ((w == el[right].start || w == el[right].end) &&
          distance(bis.curve.at(bis.curve.param(w)), w) <= slack) {
        consider(w, 0.0, -1, false);
      }
    }
    // A convex arc's region is the sector of its centre: a branch of it ends at the centre at the
    // latest, where the arc's offset collapses (beyond, its distance runs away from the bisector's).
    // Where the other element is nearer than the radius there, if only by the slack (a conic passing
    // the centre that closely), the branch ends before it, where an element bounding the sector comes
    // in: the solves find that point, and the centre would be a second position of it.
    for (int v : {left, right}) {
      const MatElement& a = el[v];
      if (a.kind == MatElement::Kind::Arc && a.ccw &&
          distance(bis.curve.at(bis.curve.param(a.center)), a.center) <= slack &&
          (flat || distanceTo(el[v == left ? right : left], a.center) >= a.radius - extra())) {
        consider(a.center, a.radius, -1, false);
      }
    }
    // The end is searched for piece by piece, each piece only about the disc at its end. The discs
    // along a piece all touch the two elements, so their union is the first and last discs and the
    // region between them that the two elements bound (the envelope of the discs), as long as the
    // feet stay on the elements (pieces stop where one leaves its element). A loop reaching into that
    // region crosses neither element (the shape is valid) nor the first disc (nothing ended the branch
    // before it), so it enters through the last disc, and its elements inside follow along the loop
    // from one in that disc; a hole may also lie wholly inside, found by a point of each hole. The
    // search thus costs the elements about the end and those reaching in, instead of all beside the
    // branch, which a uniform grid cannot tell apart where long edges crowd (a star's spikes). The two
    // elements' neighbours along their loops and the other elements of the start are solved first; their
    // end is usually the end, and the search jumps to it when its disc is no wider than twice the
    // current one (a far end of a large disc would have every element in it solved).
    ++trace_count;
    inward_radius = -1.0;  // aroundPoint: no end disc of this branch searched yet
    auto solveOnce = [&](int g) {
      if (g >= 0 && tested[g] != trace_count) {
        tested[g] = trace_count;
        solve(g);
      }
    };
    // A normal traced down to the vertex it leaves from an interior node (r = the distance to the
    // vertex, falling by the distance travelled): the disc at each point is inside the disc before it,
    // so all inside the start's, which is empty. Nothing comes nearer on the way, and the branch ends
    // at the vertex with nothing to solve or search (measured on the 10⁴ square plate: its 20,000
    // normals, all traced down, 104.5 M -> 30.8 M instructions).
    const bool down_normal = !n.boundary && std::isfinite(best) && br == 0.0 &&
                             bis.curve.kind == MaCurve::Kind::Line && bis.r.of == RadiusFunction::Of::T &&
                             std::abs(bis.r.slope) == 1.0;
    if (!down_normal) {
      for (int g : nodes[from].elements) solveOnce(g);
      for (int v : {right, left}) {
        for (int g : {el[v].prev, el[v].next}) solveOnce(g);
      }
    }
    const double min_length = std::min(mean_length, 1e-3 * diag);
    // Pieces grow by half from a short first one: many branches are short next to their radius, and
    // the last piece overshoots the end by less (its disc takes in fewer elements) than with doubling
    // (measured: 14 % fewer instructions on a plate of 10⁴ segments, 9 % on a star).
    double grow = min_length / 2;
    // Every element not solved yet is at least a gap g from x0 (the nearest box of one in the grid
    // cells about x0, or how far those cells reach): a disc at arc length l along the branch has its
    // centre within l of x0 and a radius of at most r0 + l (r is 1-Lipschitz), so none of them reaches
    // into the discs of the first (g - r0) / 2, which need no search. A branch with no end known yet
    // (a reflex vertex's normal) would otherwise grow several pieces across that empty start.
    double clear = 0.0;
    if (!std::isfinite(best)) {
      // Where long elements crowd the cells (a star's spikes), the look-up would cost more than the
      // pieces it saves: it gives up after a few elements.
      double d2 = std::numeric_limits<double>::infinity();
      int looked = 0;
      const double reach = index.queryRing(x0, 1, [&](int g, const Box& box) {
        if (tested[g] != trace_count) {
          // The distance to the element's box: a lower bound, exact for the axis-parallel lines of
          // drawings, and cheap.
          const double dx = std::max({box.min.x - x0.x, x0.x - box.max.x, 0.0});
          const double dy = std::max({box.min.y - x0.y, x0.y - box.max.y, 0.0});
          d2 = std::min(d2, dx * dx + dy * dy);
        }
        return ++looked < 32;
      });
      const double r0 = std::max(nodes[from].r, bis.r(bis.curve, t0));
      clear = (std::min(reach, std::sqrt(d2)) - r0) / 2 - near();
      // Where the cells about the start are sparse and the nearest other element well beyond the
      // start's radius, the end is likely as far as that radius: the growth starts there (measured:
      // 10 % fewer instructions on the 10⁴ square plate, 4 % at 10⁵; the stars, whose elements crowd
      // about such starts, unchanged). At a boundary vertex (r0 = 0) the empty start is the only
      // length known, and the end usually lies a fraction of it beyond: the growth starts at half of
      // it (measured: 2.9 % fewer instructions on the 10⁴ square plate, where a reflex vertex's normal
      // took two pieces after the empty one, 2.4 % on the polygon plate; unchanged at 10⁵ and on the
      // stars and arcs).
      if (reach > 0) grow = std::max({grow, std::min(r0, 4 * clear), clear / 2});
    }
    // The radius never falls below its start, where an ill-conditioned conic (two nearly tangent
    // circles of large radii) can put it a little below 0 at a boundary vertex.
    const double r_floor = std::min(-near(), bis.r(bis.curve, t0) - near());
    auto valid = [&](double ta, double tb) {
      const auto [lo, hi] = radiusRange(bis, ta, tb);
      return lo >= r_floor && hi <= diag;
    };
    // Whether the feet of both elements at the point of parameter t lie on them (at a flat joint the
    // discs all touch at the joint: there is nothing to leave).
    auto feetOn = [&](double t) {
      const Vec2 x = bis.curve.at(t);
      auto on = [&](int v) { return footAt(v, x, closestPoint(el[v], x), near()); };
      return flat || (on(right) && on(left));
    };
    int pieces = 0;
    // No piece at all for a down_normal.
    for (double done = down_normal ? best : 0.0; done < best && done < s_max; ++pieces) {
      // Pieces grow by half from at least min_length / 2 where the curve is finite, or end where a foot
      // leaves: a branch across the whole shape takes a few dozen (22 at most over the medial axis,
      // offset and command-line tests), and
      // only a numerical fault could make them shrink without end.
      if (pieces > kMaxPieces) {
        return fail("branch of elements " + std::to_string(right) + " and " + std::to_string(left) +
                        " does not advance (more than " + std::to_string(kMaxPieces) + " pieces traced)",
                    x0);
      }
      const double ta = t0 + dir * done;
      const double r_at = bis.r(bis.curve, ta);
      // No empty disc about a point of the shape is wider than its diagonal, and r < 0 is off the
      // material side: the rest of the curve (towards a parabola's or hyperbola's asymptote) is out.
      if (!(r_at <= diag && r_at >= r_floor)) {
        // An end found beyond (a conic's parameter wrapping round to a point behind) is not on the
        // valid part of the branch.
        if (best > done) best = std::numeric_limits<double>::infinity();
        break;
      }
      double ds = std::min(s_max, best) - done;
      // Straight to the end found where its disc is small, or where it is a known node (knownEnd),
      // whose disc is not searched: the pieces growing towards a regular polygon's centre searched
      // ever wider discs, each taking in the boxes of a growing part of the rim (n = 10⁴ / 2·10⁴ /
      // 3·10⁴: 0.45 / 1.22 / 4.80 s).
      const bool jump = std::isfinite(best) && valid(ta, t0 + dir * best) &&
                        (bis.r(bis.curve, t0 + dir * best) <= 2 * std::max(r_at, min_length) ||
                         knownEnd(bis, t0 + dir * best, right, left, from, t0 + dir * best, bg));
      // The first piece spans the empty start; the growth starts after it, as the end is often just
      // beyond (a reflex vertex's normal across a gap as wide as the gap to its nearest element).
      const bool empty = !jump && pieces == 0 && clear > grow;
      if (!jump) {
        // About `length` long (conic parameters are angles), and on the valid part of the curve.
        const double length = empty ? clear : grow;
        if (bis.curve.kind != MaCurve::Kind::Line) {
          ds = std::min(ds, length / std::max(bis.curve.rho(ta), 1e-300));
          while (ds > 1e-300 && lengthBound(bis.curve, ta, ta + dir * ds) > length) ds /= 2;
        } else {
          ds = std::min(ds, length);
        }
        while (ds > min_length / 2 && !valid(ta, ta + dir * ds)) ds /= 2;
        if (!empty) grow *= 1.5;
      }
      // A foot moves monotonically along the bisector, along a line or round a circle (conics are polar
      // about one element's centre, and the other element is a line or a circle about the other
      // focus), but may leave an arc and come round onto it again: conic pieces beside an arc are kept
      // to an eighth of a turn and their feet looked at in four places.
      const bool round = bis.curve.kind != MaCurve::Kind::Line &&
                         (el[right].kind == MatElement::Kind::Arc || el[left].kind == MatElement::Kind::Arc);
      if (round) ds = std::min(ds, kPi / 8);
      const int looks = round ? 4 : 1;
      bool leaves = false;
      for (int k = 1; k <= looks; ++k) {
        if (feetOn(ta + dir * ds * k / looks)) continue;
        // Up to where a foot leaves its element.
        double lo = ds * (k - 1) / looks, hi = ds * k / looks;
        for (int i = 0; i < 60 && hi - lo > 1e-15 * std::max(1.0, std::abs(ta)); ++i) {
          const double mid = (lo + hi) / 2;
          (feetOn(ta + dir * mid) ? lo : hi) = mid;
        }
        // A foot off its element from the start (at the tolerance, at a merged vertex) is no leaving.
        if (lo > 0) {
          ds = lo;
          leaves = true;
        }
        break;
      }
      const double tb = ta + dir * ds;
      auto endFound = [&] { return std::isfinite(best) ? t0 + dir * best : tb; };
      auto found = [&] { return std::isfinite(best); };
      auto endElement = [&] { return bg; };
      if (!empty) searchPiece(bis, ta, tb, dir, right, left, from, solveOnce, endFound, found, endElement);
      done += ds;
      if (leaves && done < best) {
        // Where a foot reaches the end of its element, the element continuing from there is as near:
        // the branch ends there at the latest, found here when the solutions there fall outside the
        // tolerances of `consider`.
        const Vec2 x = bis.curve.at(tb);
        const double r = bis.r(bis.curve, tb);
        if (r >= -slack) {
          best = done;
          bx = x;
          br = r;
          bg = -1;
        }
        break;
      }
    }
    // Where an element found at the start lies between `right` and `left` there, the two are no
    // longer neighbours and this branch does not exist: the start gets the elements found at it (the
    // new pairs are jobs). Elsewhere around the start they change nothing this branch needs, and the
    // start is left as it is (taking them in would re-pair branches already traced from it).
    if (!joins.empty() && slotOf(orderWith(from, notAmong(nodes[from].elements, joins)), right, left) < 0) {
      if (!merge(from, joins)) return fail("branch points of elements that do not fit together", x0);
      return;
    }
    if (!std::isfinite(best)) {
      const std::string pair = std::to_string(right) + " and " + std::to_string(left);
      return fail("branch of elements " + pair + " has no end", x0);
    }
    // Run down to where its two elements meet (r 0, no element ending it), the branch ends at that
    // boundary vertex, whose node is known, instead of a look-up at random in the node hash (the
    // square plate of 10⁶ segments: 2.0 M of its 3.5 M branches end so, and findNode went from 8.4 to
    // 2.9 % of perf's samples). Elsewhere the end is looked up by position; a branch never ends where it
    // starts (the start is found again at another computed position of the vertex only when the
    // tolerance merges distinct vertices).
    int to = bg < 0 && br == 0.0 ? vertexAt(left, bx) : -1;
    if (to < 0) to = findNode(bx, from);
    // A known vertex computed again, the pair adjacent there: its disc is not searched again.
    if (to < 0) to = vertexOfThree(bx, br, right, left, bg, from);
    NodeElements around;
    if (to < 0) {
      around = aroundPoint(bx, br, left, right, bg);
      to = sameVertex(bx, br, around, from);
    }
    if (to < 0) {
      Node m;
      m.x = bx;
      m.r = br;
      m.elements = around;
      to = addNode(std::move(m));
      const auto& order = nodes[to].elements;
      for (size_t s = 0; s < order.size(); ++s) jobs.push_back({to, order[s], order[(s + 1) % order.size()]});
    } else if (!nodes[to].boundary && slotAt(to, left, right) < 0) {
      // The arriving pair is not adjacent at the node found: the elements at the two computed
      // positions of the vertex differ by what the tolerance admits; the vertex has all of them.
      if (around.empty()) around = aroundPoint(bx, br, left, right, bg);
      if (!merge(to, around)) return fail("branch points of elements that do not fit together", bx);
    }
    double t_to = bis.curve.param(nodes[to].x);
    // Arriving, the edge is the one from `left` to `right` counter-clockwise around the end node.
    Node& m = nodes[to];
    const int found = slotAt(to, left, right);
    if (found < 0 && oneVertex(from, to)) {
      if (!fold(from, to)) return fail("branch points of elements that do not fit together", bx);
      return;
    }
    if (found < 0 || attached.get(to, found)) {
      std::ostringstream os;
      os << "branch of elements " << right << " and " << left << " arrives at a branch point that "
         << (found < 0 ? "does not have them adjacent" : "already has that branch") << " (its elements";
      for (int x : m.elements) os << " " << x;
      os << ")";
      return fail(os.str(), m.x);
    }
    attached.set(to, found);
    attached.set(from, slot);
    if (bis.curve.kind != MaCurve::Kind::Line) {
      // Conic parameters are angles: keep t_to on the travelled side of t_from.
      t_to = t0 + dir * best;
    }
    MaBranch b;
    b.element_a = std::min(left, right);
    b.element_b = std::max(left, right);
    b.start = from;
    b.end = to;
    b.curve = bis.curve;
    b.t0 = t0;
    b.t1 = t_to;
    b.r = bis.r;
    edges.push_back(b);
    sides.push_back({left, right});
  }

  void fail(const std::string& what, Vec2 at) {
    if (!error.empty()) return;
    std::ostringstream os;
    os << what << ", near (" << at.x + frame.x << ", " << at.y + frame.y << ")";
    error = os.str();
  }

  // Boundary vertices: one node per vertex of a loop, with the edges that start there (the normals at
  // a reflex vertex in `later`, see run).
  static constexpr double kDeferTurn = 1e-2;
  void startNodes() {
    for (int i = 0; i < static_cast<int>(el.size()); ++i) {
      const MatElement& p = el[i];
      if (p.kind == MatElement::Kind::ReflexVertex) continue;
      const MatElement& nx = el[p.next];
      Node n;
      n.x = p.end;
      n.boundary = true;
      if (nx.kind == MatElement::Kind::ReflexVertex) {
        // Reflex: the normals of the element ending here and of the one starting here.
        n.elements = {nx.next, p.next, i};
      } else {
        if (p.next == i) continue;  // a full circle has no vertex
        n.elements = {p.next, i};
      }
      // A reflex vertex turning by less than kDeferTurn keeps its normals first: its region is a wedge
      // that thin, and a branch of its two neighbours arriving from inside met it within near() of
      // where the wedge had to end it (the 10⁶ bent star: a turn of 3.2e-5 between two arcs failed the
      // first tolerance), where traced up from the vertex it is found as the first thing met.
      const bool defer =
          nx.kind == MatElement::Kind::ReflexVertex && std::abs(mat::jointTurn(p, el[nx.next])) >= kDeferTurn;
      const int id = addNode(std::move(n));
      vertex_node[i] = id;
      if (nx.kind == MatElement::Kind::ReflexVertex) vertex_node[p.next] = id;
      attached.set(id, static_cast<int>(nodes[id].elements.size()) - 1);  // the outside, last element to first
      const auto& order = nodes[id].elements;
      for (size_t s = 0; s < order.size(); ++s) {
        if (!attached.get(id, s)) (defer ? later : starts).push_back({id, order[s], order[(s + 1) % order.size()]});
      }
    }
  }

  // The order of the branches. First those of the boundary vertices, in loop order: a branch of two
  // nearly tangent arcs is traced as the normal at their joint (nearlyFlat), where from the branch
  // point at its other end the conic of two nearly coincident circles is too ill-conditioned to
  // follow (depth first from the start, 31 of the survey's 3,291 inputs failed the first tolerance,
  // 16 of them "has no end", as DejaVuSans U+03A9). Then the branch points' own branches depth
  // first (last in, first out): the next branch leaves the branch point made last, whose elements,
  // sites and grid cells are still in cache. Breadth first, the pending branches formed a front
  // across the whole shape, too much to stay in cache from 10⁵ elements on: a plate of 5000 × 50
  // square holes took 0.68 of the time of one of 500 × 500 (medians of 3 alternating rounds), and
  // at 10⁶, single runs alternating (a slow spell of the machine), the square plate went from 18.0
  // to 14.8 s, the polygon plate 33.8 to 20.9 s, the star 29.9 to 25.9 s. The normals at reflex
  // vertices (but nearly flat ones, see kDeferTurn) wait (`later`) until nothing else is left: by
  // then they have been traced down from the node at their other end (all of them, on the 10⁴
  // plates), which costs no search (see down_normal), where tracing them up from the vertex
  // searches for that node. Measured on the 10⁴ square plate, whose 20,000 normals are 57 % of its
  // branches: 571.7 M -> 381.1 M instructions in all (with down_normal); the polygon plate 943.6 M
  // -> 674.5 M, the star 771.4 M -> 598.9 M (-> 618.1 M with its nearly flat ones traced up, and
  // pseudoAngle).
  bool nextJob(Job& j) {
    if (!starts.empty()) {
      j = starts.front();
      starts.pop_front();
    } else if (!jobs.empty()) {
      j = jobs.back();
      jobs.pop_back();
    } else if (!later.empty()) {
      j = later.front();
      later.pop_front();
    } else {
      return false;
    }
    return true;
  }

  // A diagram of n elements has about 3n branches, each traced once but where a branch point gains
  // elements (2.5 traces per element at most over the medial axis tests); a tracing that keeps finding
  // new branch points, each starting branches of its own, never ends (the survey's triangle with
  // three square holes 10^6 from the origin had 59,000 nodes for its 25 elements after 9 s). Beyond
  // this many traces it is an error naming the branch it was at.
  static constexpr long long kTracesPerElement = 16, kTracesLeeway = 1024;

  void run() {
    startNodes();
    const long long most = kTracesPerElement * static_cast<long long>(el.size()) + kTracesLeeway;
    long long traced = 0;
    Job j;
    while (error.empty() && nextJob(j)) {
      if (folded_into[j.node] >= 0) continue;
      const int slot = slotAt(j.node, j.right, j.left);
      if (slot < 0 || attached.get(j.node, slot)) continue;
      if (++traced > most) {
        std::ostringstream os;
        os << "the medial axis does not close: more than " << most << " branches traced for " << el.size()
           << " elements, the last of elements " << j.right << " and " << j.left;
        return fail(os.str(), nodes[j.node].x);
      }
      trace(j.node, slot);
    }
  }
};

// The medial axis traced at absolute tolerance tol, checked by its invariants, all in the frame whose
// origin is `frame` (the elements are given in it; messages name positions of the shape). The axis takes the
// elements; where it fails, they are given back (not copied for each tolerance: they are a tenth of
// the memory touched, and fresh memory costs more than the copying).
MedialAxis traceAxis(std::vector<MatElement>& elements, double diag, double tol, const MatParams& params,
                     Vec2 frame) {
  mat::Diagram d;
  {
    // The tracer's index and bookkeeping are freed before the MedialAxis is built (peak memory).
    Tracer tracer(elements, diag, tol, frame);
    tracer.run();
    tracer.compact();
    if (!tracer.error.empty()) {
      MedialAxis bad;
      bad.error = tracer.error;
      return bad;
    }
    d.nodes = std::move(tracer.nodes);
    d.edges = std::move(tracer.edges);
    d.sides = std::move(tracer.sides);
    d.vertex_node = std::move(tracer.vertex_node);
  }
  MedialAxis axis = mat::assemble(std::move(elements), std::move(d), tol, params, frame);
  // The invariants cost a few percent of the computation; a wrong axis must never leave silently.
  if (axis.error.empty()) {
    const std::vector<std::string> problems = checkMedialAxis(axis);
    if (!problems.empty()) {
      MedialAxis bad;
      bad.error = "inconsistent medial axis: " + problems.front();
      bad.elements = std::move(axis.elements);
      axis = std::move(bad);
    }
  }
  if (!axis.error.empty()) {
    elements = std::move(axis.elements);
    axis.elements.clear();
  }
  return axis;
}

// The origin of the frame the axis is computed in (see computeMedialAxis).
Vec2 frameOrigin(const Box& box) {
  const double diag = box.diagonal();
  if (!(diag > 0) || !isFinite(box.min) || !isFinite(box.max)) return Vec2{0.0};
  const double unit = std::exp2(std::ceil(std::log2(diag)));
  const Vec2 centre = 0.5 * (box.min + box.max);
  return {unit * std::round(centre.x / unit), unit * std::round(centre.y / unit)};
}

// The axis computed in the frame at `frame`, moved back to the shape: every position (elements,
// branch points, the curves' foci and origins) by the frame's origin. Curve parameters, radius
// functions and everything else are the same in both.
MedialAxis toShapeFrame(MedialAxis axis, Vec2 frame) {
  if (frame == Vec2{0.0}) return axis;
  for (MatElement& e : axis.elements) {
    e.start += frame;
    e.end += frame;
    e.center += frame;
  }
  for (BranchPoint& p : axis.branch_points) p.position += frame;
  for (MaBranch& b : axis.branches) b.curve.origin += frame;
  return axis;
}

}  // namespace

MedialAxis computeMedialAxis(const Shape& shape, const MatParams& params) {
  // No normalised copy: matElements reads each loop in the orientation normalize gives it.
  MedialAxis out;
  const double diag = shape.boundingBox().diagonal();
  for (const auto* loop : {&shape.outer}) {
    for (const auto& e : loop->elements) {
      if (std::holds_alternative<Nurbs>(e)) {
        out.error = "free-form curve in the outer loop: approximate curves by lines and arcs first";
        return out;
      }
    }
  }
  for (size_t h = 0; h < shape.holes.size(); ++h) {
    for (const auto& e : shape.holes[h].elements) {
      if (std::holds_alternative<Nurbs>(e)) {
        out.error = "free-form curve in hole " + std::to_string(h + 1) + ": approximate curves first";
        return out;
      }
    }
  }
  std::vector<MatElement> elements = matElements(shape);
  // The axis is computed relative to the shape: a shape far from the origin (a CAD part in world
  // coordinates) would otherwise lose to cancellation every digit of the coordinates' magnitude beyond
  // its size, which decides which positions are one branch point (four of the survey's shapes 10^3 to
  // 10^6 times their size from the origin failed, one still running after 20 s). The frame's origin is
  // the bounding-box centre rounded to a multiple of the power of two at least the diagonal: the elements'
  // coordinates less it are then exact (Sterbenz) and come back exactly, a translation of the shape by
  // such a multiple gives the same axis moved, and a shape about the origin keeps the frame it had.
  const Vec2 frame = frameOrigin(shape.boundingBox());
  for (MatElement& e : elements) {
    e.start -= frame;
    e.end -= frame;
    e.center -= frame;
  }
  const double tol = std::max(params.merge_tolerance, 1e-14) * (diag > 0 ? diag : 1.0);
  // Which positions are one branch point and which elements are at it are tolerance decisions; where
  // nearly co-circular elements make them inconsistent at one tolerance (a circle drawn as dozens of
  // arcs, vertices 1e-8 of the diagonal apart), another one usually resolves them. The axis records
  // the tolerance it was traced at; the error reported is that of the first.
  MedialAxis first;
  for (const double factor : {1.0, 8.0, 1.0 / 8, 64.0, 1.0 / 64, 512.0, 4096.0}) {
    MedialAxis axis = traceAxis(elements, diag, tol * factor, params, frame);
    if (axis.error.empty()) return toShapeFrame(std::move(axis), frame);
    if (factor == 1.0) first = std::move(axis);
  }
  return first;
}

}  // namespace matmesh
