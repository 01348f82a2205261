// From the traced diagram to the MedialAxis (Gursoy & Patrikalakis 3.2-3.4): branch points classified by
// the radius function (initial: local minimum of r, where two nonadjacent offset elements first touch;
// final: local maximum, where a contour vanishes; intermediate: fronts merging), the effective offset
// distances H (eq. 8), the threshold angle TA (3.2) deciding which convex-vertex bisectors are MA
// branches, and the Voronoi regions as faces of a half-edge structure (3.4).
#include "../geometry/huge_pages.hpp"
#include "../geometry/prefetch.hpp"
#include "diagram.hpp"

#include <matmesh/curves.hpp>

#include <algorithm>
#include <tuple>
#include <cmath>
#include <sstream>

namespace matmesh::mat {
namespace {

// Material angle at the joint where element p ends and q starts (π: flat; below π: convex).
double materialAngle(const MatElement& p, const MatElement& q) { return kPi - jointTurn(p, q); }

// Whether node n lies in the convex hull of its feet on its elements: the directions to them leave no
// angular gap wider than π. A convex arc centred at the node has all its points as feet. `angles` is
// scratch space, reused across nodes.
bool amidFeet(const std::vector<MatElement>& el, const DiagramNode& n, double tol, std::vector<double>& angles) {
  angles.clear();
  auto add = [&](Vec2 q) {
    if (distance(q, n.x) > tol) angles.push_back(std::atan2(q.y - n.x.y, q.x - n.x.x));
  };
  for (int e : n.elements) {
    const MatElement& a = el[e];
    if (a.kind == MatElement::Kind::Arc && distance(a.center, n.x) <= near(tol)) {
      const Arc arc{a.center, a.radius, a.start, a.end, a.ccw};
      for (int k = 0; k <= 8; ++k) add(arc.at(k / 8.0));
    } else {
      add(closestPoint(a, n.x));
    }
  }
  if (angles.size() < 2) return false;
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * kPi - angles.back();
  for (size_t k = 1; k < angles.size(); ++k) gap = std::max(gap, angles[k] - angles[k - 1]);
  return gap <= kPi + 1e-9;
}

// The parameter of an interior local minimum of r on (t0, t1), if the branch has one.
bool interiorMinimum(const MaBranch& b, double tol, double& tmin) {
  const double t0 = b.t0, t1 = b.t1;
  const double lo = std::min(t0, t1), hi = std::max(t0, t1);
  auto isMinimum = [&](double t) {
    if (!(t > lo && t < hi)) return false;
    const double r = b.r(b.curve, t);
    const double d = std::max((hi - lo) * 1e-4, 1e-9);
    if (r < b.r(b.curve, t0) - tol && r < b.r(b.curve, t1) - tol && b.r(b.curve, t - d) >= r &&
        b.r(b.curve, t + d) >= r) {
      tmin = t;
      return true;
    }
    return false;
  };
  if (b.r.of == RadiusFunction::Of::Hypot) return isMinimum(0.0);
  if (b.r.of == RadiusFunction::Of::Rho && b.curve.den1 != 0) {
    const double k0 = std::ceil((lo - b.curve.axis) / kPi), k1 = std::floor((hi - b.curve.axis) / kPi);
    for (double k = k0; k <= k1; ++k) {
      if (isMinimum(b.curve.axis + k * kPi)) return true;
    }
  }
  return false;
}

}  // namespace

MedialAxis assemble(std::vector<MatElement> elements, Diagram d, double tol, const MatParams& params,
                    Vec2 frame) {
  MedialAxis m;
  m.elements = std::move(elements);
  m.tolerance = tol;
  const auto& el = m.elements;
  const double ta = params.threshold_angle_deg * kPi / 180.0;
  // A failed axis keeps only the error and the elements (given back for another tolerance).
  auto fail = [&](const std::string& what) {
    MedialAxis bad;
    bad.error = what;
    bad.elements = std::move(m.elements);
    return bad;
  };

  // The passes below look elements, nodes and branches up at random, and those are 88, 72 and 144
  // bytes each: what they need is copied into dense arrays first (on the 10⁵ square plate perf put
  // 37 % of assembling's samples on three such lookups).
  const int ne = static_cast<int>(el.size());
  HugeVector<int> next(ne);
  HugeVector<char> reflex(ne);
  // The boundary nodes where each element starts and ends bound its region.
  const HugeVector<int> end_node = std::move(d.vertex_node);
  HugeVector<int> start_node(ne);
  for (int e = 0; e < ne; ++e) {
    next[e] = el[e].next;
    reflex[e] = el[e].kind == MatElement::Kind::ReflexVertex;
    start_node[e] = end_node[el[e].prev];
  }

  // Branch points: one per node; initial ones are added where branches are split. Whether an interior
  // node lies amid its feet decides its kind below. The nodes are freed then (peak memory: the
  // half-edges come next).
  const int node_count = static_cast<int>(d.nodes.size());
  reserveHuge(m.branch_points, node_count + d.edges.size() / 4);
  HugeVector<char> boundary(node_count, 0), convex_ok(node_count, 0), amid(node_count, 0);
  std::vector<double> angles;
  for (int i = 0; i < node_count; ++i) {
    const auto& n = d.nodes[i];
    if (i + kPrefetchAhead < node_count) {
      for (int e : d.nodes[i + kPrefetchAhead].elements) prefetch(&el[e]);
    }
    BranchPoint p;
    p.position = n.x;
    p.h = n.r;
    p.elements.assign(n.elements.begin(), n.elements.end());
    std::sort(p.elements.begin(), p.elements.end());
    if (n.boundary) {
      boundary[i] = 1;
      const int q = n.elements.front(), e = n.elements.back();
      const bool convex = n.elements.size() == 2 && materialAngle(el[e], el[q]) < kPi - kFlatAngle;
      convex_ok[i] = convex && materialAngle(el[e], el[q]) <= ta + 1e-12;
      p.kind = convex_ok[i] ? BranchPoint::Kind::ConvexVertex : BranchPoint::Kind::BoundaryVertex;
    } else {
      amid[i] = amidFeet(el, n, tol, angles);
    }
    m.branch_points.push_back(std::move(p));
  }
  decltype(d.nodes)().swap(d.nodes);

  // The passes over the edges (the branches to be) are few: they are 144 bytes each, and on a large
  // axis every pass misses the cache once per 64 bytes (on the 10⁵ square plate, a cache of 4 MiB
  // simulated, each pass cost about 0.35 M of assembling's 6.5 M misses).
  // Which edges are Voronoi edges: between two neighbours on the loop, an edge is an MA branch only
  // from a convex vertex within the threshold angle. Edges with an interior minimum of r are split
  // there, at an initial branch point each (numbered in edge order); the branches are the edges taken
  // over and spread out in place from the back, each split edge's two pieces next to each other.
  std::vector<std::pair<size_t, double>> splits;
  for (size_t i = 0; i < d.edges.size(); ++i) {
    MaBranch& e = d.edges[i];
    const int a = d.sides[i].left, c = d.sides[i].right;
    if (next[a] == c || next[c] == a) {
      const int node = boundary[e.start] ? e.start : e.end;
      e.voronoi_edge = !(boundary[node] && convex_ok[node]);
    }
    double tm = 0;
    if (!interiorMinimum(e, tol, tm)) continue;
    BranchPoint p;
    p.kind = BranchPoint::Kind::Initial;
    p.position = e.curve.at(tm);
    p.h = e.r(e.curve, tm);
    p.elements = {e.element_a, e.element_b};
    m.branch_points.push_back(std::move(p));
    splits.push_back({i, tm});
  }
  const int first_split = node_count;
  const size_t traced = d.edges.size();
  m.branches = std::move(d.edges);
  std::vector<EdgeSides> sides = std::move(d.sides);
  m.branches.resize(traced + splits.size());
  sides.resize(traced + splits.size());
  // Those before the first split stay where they are (most, or all: a pass over every branch less).
  for (size_t i = traced, w = m.branches.size(), k = splits.size(); k > 0 && i-- > 0;) {
    const MaBranch b = m.branches[i];
    const EdgeSides side = sides[i];
    if (k > 0 && splits[k - 1].first == i) {
      --k;
      const int id = first_split + static_cast<int>(k);
      MaBranch before = b, after = b;
      before.end = after.start = id;
      before.t1 = after.t0 = splits[k].second;
      m.branches[--w] = after;
      sides[w] = side;
      m.branches[--w] = before;
      sides[w] = side;
    } else {
      m.branches[--w] = b;
      sides[w] = side;
    }
  }

  // Half-edges: every region's own element, then both sides of every branch, linked at the points
  // below. first_out counts the half-edges leaving each point.
  reserveHuge(m.regions, ne);
  m.regions.resize(ne);
  reserveHuge(m.half_edges, ne + 2 * m.branches.size());
  std::vector<int> first_out(m.branch_points.size() + 1, 0);
  for (int e = 0; e < ne; ++e) {
    if (start_node[e] < 0 || end_node[e] < 0) return fail("element " + std::to_string(e) + " has no end vertex");
    HalfEdge h;
    h.kind = HalfEdge::Kind::Element;
    h.index = e;
    h.origin = start_node[e];
    h.target = end_node[e];
    h.region = e;
    m.regions[e] = {e, static_cast<int>(m.half_edges.size())};
    m.half_edges.push_back(h);
    ++first_out[h.origin + 1];
  }

  // Kinds of the interior nodes. A branch point where the offset contour changes topology is a
  // critical point of the distance to the boundary, which is where the point lies in the convex hull
  // of its nearest boundary points (its feet): there a contour vanishes (final: r goes up along no MA
  // branch, a local maximum) or two fronts touch (initial: a saddle). Elsewhere a front element just
  // shrinks to nothing (intermediate), as a convex arc does at its centre, whose feet are the whole
  // arc. r is quadratic in the parameter at an extremum, so the probe goes 1e-4 into the branch. The
  // branches rising from each point are counted in the pass that gives the points their branches
  // (ascending; most points keep them inline, the others grow) and the branches their half-edges.
  std::vector<int> up(m.branch_points.size(), 0);
  for (int i = 0; i < static_cast<int>(m.branches.size()); ++i) {
    const MaBranch& b = m.branches[i];
    if (i + kPrefetchAhead < static_cast<int>(m.branches.size())) {
      const MaBranch& ahead = m.branches[i + kPrefetchAhead];
      prefetch(&m.branch_points[ahead.start].branches);
      prefetch(&m.branch_points[ahead.end].branches);
    }
    BranchPoint &ps = m.branch_points[b.start], &pe = m.branch_points[b.end];
    ps.branches.push_back(i);
    pe.branches.push_back(i);
    const int id = static_cast<int>(m.half_edges.size());
    HalfEdge h;
    h.kind = HalfEdge::Kind::Branch;
    h.index = i;
    h.origin = b.start;
    h.target = b.end;
    h.region = sides[i].left;
    h.twin = id + 1;
    m.half_edges.push_back(h);
    h.reversed = true;
    std::swap(h.origin, h.target);
    h.region = sides[i].right;
    h.twin = id;
    m.half_edges.push_back(h);
    ++first_out[b.start + 1];
    ++first_out[b.end + 1];
    if (b.voronoi_edge) continue;
    auto rises = [&](const BranchPoint& p, double s) { return b.radiusAt(s) - p.h > 1e-13 * std::max(p.h, tol); };
    up[b.start] += rises(ps, 1e-4);
    up[b.end] += rises(pe, b.end == b.start ? 1e-4 : 1 - 1e-4);  // a loop: from its start twice
  }
  std::vector<EdgeSides>().swap(sides);  // (freed before the largest arrays of the linking below)
  // Offset stages: the distinct h of initial, intermediate and final branch points (every interior
  // node, and the points where edges were split).
  std::vector<std::pair<double, int>> events;
  for (int i = 0; i < node_count; ++i) {
    if (boundary[i]) continue;
    m.branch_points[i].kind = !amid[i]     ? BranchPoint::Kind::Intermediate
                              : up[i] == 0 ? BranchPoint::Kind::Final
                                           : BranchPoint::Kind::Initial;
    events.push_back({m.branch_points[i].h, i});
  }
  for (int i = first_split; i < static_cast<int>(m.branch_points.size()); ++i) {
    events.push_back({m.branch_points[i].h, i});
  }
  std::sort(events.begin(), events.end());
  for (const auto& [h, i] : events) {
    if (m.stages.empty() || h - m.stages.back().h > 64 * tol) m.stages.push_back({h, {}});
    m.stages.back().branch_points.push_back(i);
  }
  std::vector<std::pair<double, int>>().swap(events);
  std::vector<int>().swap(up);

  // A reflex vertex's own half-edge has zero length: its region arrives at the vertex along one normal,
  // runs along it, and leaves along the other; it is linked after the others.
  auto zeroLength = [&](const HalfEdge& h) { return h.kind == HalfEdge::Kind::Element && reflex[h.index]; };
  // The half-edges leaving each branch point (a few per point) with their regions beside them (-1 for
  // a zero-length one), looked up by region: in the half-edges themselves, each look-up would read a
  // 32-byte half-edge somewhere else in memory.
  const int nh = static_cast<int>(m.half_edges.size());
  std::vector<int> out_edges(nh), out_region(nh);
  for (size_t p = 1; p < first_out.size(); ++p) first_out[p] += first_out[p - 1];
  {
    std::vector<int> fill(first_out.begin(), first_out.end() - 1);
    for (int i = 0; i < nh; ++i) {
      const HalfEdge& h = m.half_edges[i];
      if (h.origin < 0) continue;
      const int k = fill[h.origin]++;
      out_edges[k] = i;
      out_region[k] = zeroLength(h) ? -1 : h.region;
    }
  }
  // A wide point's half-edges by region, so that `leaving` finds one in O(log k): at a regular
  // polygon's centre each of its k half-edges, and each arriving there, looked through all k.
  constexpr int kWide = 16;
  for (size_t p = 0; p + 1 < first_out.size(); ++p) {
    const int lo = first_out[p], hi = first_out[p + 1];
    if (hi - lo <= kWide) continue;
    std::vector<std::pair<int, int>> by_region;
    for (int k = lo; k < hi; ++k) by_region.push_back({out_region[k], out_edges[k]});
    std::sort(by_region.begin(), by_region.end());
    for (int k = lo; k < hi; ++k) std::tie(out_region[k], out_edges[k]) = by_region[k - lo];
  }
  const int none = nh;
  auto leaving = [&](int region, int origin) {
    if (origin < 0) return none;
    const int lo = first_out[origin], hi = first_out[origin + 1];
    if (hi - lo > kWide) {
      const int k = static_cast<int>(std::lower_bound(out_region.begin() + lo, out_region.begin() + hi, region) -
                                     out_region.begin());
      return k < hi && out_region[k] == region ? out_edges[k] : none;
    }
    for (int k = lo; k < hi; ++k) {
      if (out_region[k] == region) return out_edges[k];
    }
    return none;
  };
  for (int p = 0; p < static_cast<int>(m.branch_points.size()); ++p) {
    for (int k = first_out[p]; k < first_out[p + 1]; ++k) {
      if (out_region[k] < 0 || leaving(out_region[k], p) == out_edges[k]) continue;
      std::ostringstream os;
      const Vec2 x = m.branch_points[p].position + frame;
      os << "region of element " << out_region[k] << " leaves branch point (" << x.x << ", " << x.y << ") twice";
      return fail(os.str());
    }
  }
  for (int i = 0; i < static_cast<int>(m.half_edges.size()); ++i) {
    auto& h = m.half_edges[i];
    // The look-ups of `leaving` two steps deep: the point's range, then its half-edges.
    if (i + 2 * kPrefetchAhead < nh && m.half_edges[i + 2 * kPrefetchAhead].target >= 0) {
      prefetch(&first_out[m.half_edges[i + 2 * kPrefetchAhead].target]);
    }
    if (i + kPrefetchAhead < nh && m.half_edges[i + kPrefetchAhead].target >= 0) {
      const int k = first_out[m.half_edges[i + kPrefetchAhead].target];
      if (k < nh) {
        prefetch(&out_region[k]);
        prefetch(&out_edges[k]);
      }
    }
    if (zeroLength(h)) continue;
    if (h.kind == HalfEdge::Kind::Branch && reflex[h.region] && h.target == start_node[h.region]) {
      const int z = m.regions[h.region].half_edge;
      h.next = z;
      m.half_edges[z].prev = i;
      const int out = leaving(h.region, h.target);
      if (out == none) return fail("region of reflex vertex " + std::to_string(h.region) + " is open");
      m.half_edges[z].next = out;
      m.half_edges[out].prev = z;
      continue;
    }
    const int it = leaving(h.region, h.target);
    if (it == none) {
      std::ostringstream os;
      const Vec2 x = m.branch_points[h.target].position + frame;
      os << "region of element " << h.region << " is open at (" << x.x << ", " << x.y << ")";
      return fail(os.str());
    }
    h.next = it;
    m.half_edges[it].prev = i;
  }
  return m;
}

}  // namespace matmesh::mat
