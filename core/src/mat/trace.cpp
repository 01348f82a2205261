// computeMedialAxis: Gursoy & Patrikalakis 3.2-3.4 (Algorithm 1) computed branch by branch.
//
// Design. The paper finds branch points as equidistant points of element pairs and triplets (eq. 6)
// that pass the admissibility test d(p, e_n) >= h for every element (eq. 7), and orders them by offset
// distance (eq. 8): O(n³). We apply the same two tests along each MA branch instead: a branch S(a, b)
// leaves a known branch point on the exact bisector of a and b, and ends at the first point where
// another element e_n comes as close as a and b (eq. 7 stops holding), which is the equidistant point
// of (a, b, e_n) (eq. 6a) nearest along the bisector. Tracing starts at the boundary vertices (convex
// vertices start a bisector, reflex and flat vertices the normals), and every branch point found
// starts the branches between angularly consecutive elements of the point. Only the interior is
// traced (Boost.Polygon builds the whole-plane diagram). Why this and not a kinetic wavefront or an
// incremental whole-plane Voronoi diagram:
//  - simultaneous events (a square's centre, a regular polygon, co-circular points) are no special
//    case: a branch point is a position, and its elements are all elements at distance h within the
//    tolerance, so a degree-k point comes out as one point, never perturbed into k-2 close ones;
//  - arcs need nothing but their site (sites.hpp) and their distance function;
//  - the offset stages follow from the radius function afterwards (initial: local minima of r along a
//    branch; intermediate: fronts merging; final: local maxima), exactly, without simulating fronts.
// The intrusion query scans all elements for now (O(n) per branch, O(n²) in all); a spatial index over
// element boxes with discs swept along the branch is the next step to O(n log n) (see the report).
#include <matmesh/mat.hpp>

#include "diagram.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <sstream>
#include <unordered_map>

namespace matmesh {
namespace {

using mat::Site;

struct Node {
  Vec2 x;
  double r = 0.0;
  std::vector<int> order;  // elements counter-clockwise around x (boundary nodes: see startNodes)
  std::vector<char> attached;  // attached[i]: the edge between order[i] and order[i+1] is known
  bool boundary = false;
};

using Edge = mat::DiagramEdge;

struct Tracer {
  const std::vector<MatElement>& el;
  std::vector<Site> sites;
  double diag = 1.0, tol = 1e-9;  // tol: absolute, equality of distances and positions
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::unordered_map<long long, std::vector<int>> grid;
  double cell = 1.0;
  struct Job {
    int node, slot;
  };
  std::deque<Job> jobs;
  std::string error;

  Tracer(const std::vector<MatElement>& elements, double diagonal, double tolerance)
      : el(elements), diag(diagonal), tol(tolerance), cell(std::max(16 * tolerance, 1e-300)) {
    for (const auto& e : el) sites.push_back(mat::siteOf(e));
  }

  // One length decides everything: two points closer than this are one branch point, and an element
  // this close to a point's radius is at the point.
  double near() const { return 8 * tol; }

  long long key(long long i, long long j) const { return i * 73856093LL ^ j * 19349663LL; }

  int findNode(Vec2 x) const {
    const long long i = static_cast<long long>(std::floor(x.x / cell));
    const long long j = static_cast<long long>(std::floor(x.y / cell));
    for (long long di = -1; di <= 1; ++di) {
      for (long long dj = -1; dj <= 1; ++dj) {
        const auto it = grid.find(key(i + di, j + dj));
        if (it == grid.end()) continue;
        for (int n : it->second) {
          if (distance(nodes[n].x, x) <= near()) return n;
        }
      }
    }
    return -1;
  }

  int addNode(Node n) {
    const int id = static_cast<int>(nodes.size());
    const long long i = static_cast<long long>(std::floor(n.x.x / cell));
    const long long j = static_cast<long long>(std::floor(n.x.y / cell));
    grid[key(i, j)].push_back(id);
    nodes.push_back(std::move(n));
    return id;
  }

  // Elements at distance r from x, counter-clockwise by the direction of their nearest points; elements
  // sharing a nearest point (a vertex) follow the loop order, as seen from inside the material.
  std::vector<int> aroundPoint(Vec2 x, double r, int a, int b, int c) const {
    struct Foot {
      int e;
      double angle;
      Vec2 q;
    };
    std::vector<Foot> feet;
    for (int e = 0; e < static_cast<int>(el.size()); ++e) {
      // The supporting curve at distance r too: a segment whose nearest point is its end point counts
      // only on its normal there (not where a reflex vertex beyond that end is the nearer element).
      const Vec2 q = closestPoint(el[e], x);
      const double slack = near();
      if (e == a || e == b || e == c ||
          (std::abs(distance(q, x) - r) <= slack && std::abs(sites[e].dist(x) - r) <= slack)) {
        feet.push_back({e, std::atan2(q.y - x.y, q.x - x.x), q});
      }
    }
    std::sort(feet.begin(), feet.end(), [](const Foot& f, const Foot& g) { return f.angle < g.angle; });
    // Runs of one shared nearest point: put them in loop order.
    std::vector<int> out;
    for (size_t i = 0; i < feet.size();) {
      size_t j = i + 1;
      while (j < feet.size() && distance(feet[j].q, feet[i].q) <= near()) ++j;
      std::vector<int> run;
      for (size_t k = i; k < j; ++k) run.push_back(feet[k].e);
      if (run.size() > 1) {
        int head = run[0];
        for (int e : run) {
          if (std::find(run.begin(), run.end(), el[e].prev) == run.end()) head = e;
        }
        std::vector<int> chain{head};
        while (chain.size() < run.size()) {
          const int nx = el[chain.back()].next;
          if (std::find(run.begin(), run.end(), nx) == run.end()) break;
          chain.push_back(nx);
        }
        if (chain.size() == run.size()) run = chain;
      }
      out.insert(out.end(), run.begin(), run.end());
      i = j;
    }
    // The first and last runs may be one run split by the angle cut at ±π.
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

  bool equidistantFrom(int e, Vec2 x, double r, double slack) const {
    return std::abs(distanceTo(el[e], x) - r) <= slack;
  }

  // Follows S(a, b) from node `from` in direction dir; returns the end node id, or -1 with `error` set.
  void trace(int from, int slot) {
    Node& n = nodes[from];
    const int k = static_cast<int>(n.order.size());
    const int right = n.order[slot], left = n.order[(slot + 1) % k];
    const Vec2 x0 = n.x;
    Edge e;
    e.from = from;
    e.left = left;
    e.right = right;
    e.bis = mat::bisector(sites[right], sites[left], tol);
    if (!e.bis.ok) return fail("no bisector of elements " + std::to_string(right) + " and " + std::to_string(left), x0);
    const double t0 = e.bis.curve.param(x0);
    // Leave x0 into the angular sector from the right element's nearest point to the left one's.
    int dir = 1;
    {
      const Vec2 qa = closestPoint(el[right], x0), qb = closestPoint(el[left], x0);
      const Vec2 d = tangentAt(e.bis, t0);
      if (n.boundary) {
        // From a boundary vertex into the material: the radius grows.
        const double dt = e.bis.curve.kind == MaCurve::Kind::Line ? 1e-6 * diag : 1e-6;
        dir = e.bis.r(e.bis.curve, t0 + dt) > e.bis.r(e.bis.curve, t0 - dt) ? 1 : -1;
      } else if (distance(qa, qb) <= near()) {
        // Two elements sharing their nearest point (a vertex): the branch runs down to it.
        dir = dot(d, qa - x0) >= 0 ? 1 : -1;
      } else {
        const double aa = std::atan2(qa.y - x0.y, qa.x - x0.x);
        double sector = std::atan2(qb.y - x0.y, qb.x - x0.x) - aa;
        if (sector <= 0) sector += 2 * kPi;
        double ad = std::atan2(d.y, d.x) - aa;
        if (ad < 0) ad += 2 * kPi;
        dir = ad < sector ? 1 : -1;
      }
    }
    const double slack = near();
    double best = std::numeric_limits<double>::infinity();
    Vec2 bx;
    double br = 0;
    int bg = -1;
    auto consider = [&](Vec2 x, double r, int g) {
      if (!(r >= -slack)) return;
      const double s = step(e.bis, t0, e.bis.curve.param(x), dir);
      if (!(s > 0) || distance(x, x0) <= near() || s >= best) return;
      if (!equidistantFrom(right, x, r, slack) || !equidistantFrom(left, x, r, slack)) return;
      if (g >= 0 && !equidistantFrom(g, x, r, slack)) return;
      best = s;
      bx = x;
      br = r;
      bg = g;
    };
    std::array<mat::Equidistant, 4> sol;
    for (int g = 0; g < static_cast<int>(el.size()); ++g) {
      if (g == left || g == right) continue;
      int m = mat::equidistant(sites[right], sites[left], sites[g], tol, sol);
      for (int i = 0; i < m; ++i) consider(sol[i].x, sol[i].r, g);
      if (el[g].kind == MatElement::Kind::ReflexVertex) continue;
      // Its end points, where they are not reflex vertices (elements of their own).
      for (Vec2 w : {el[g].start, el[g].end}) {
        const bool reflex_start = el[el[g].prev].kind == MatElement::Kind::ReflexVertex && w == el[g].start;
        const bool reflex_end = el[el[g].next].kind == MatElement::Kind::ReflexVertex && w == el[g].end;
        if (reflex_start || reflex_end) continue;
        m = mat::equidistant(sites[right], sites[left], Site::point(w), tol, sol);
        for (int i = 0; i < m; ++i) consider(sol[i].x, sol[i].r, g);
      }
    }
    // The branch may run down to the boundary vertex where its two elements meet (r = 0 there).
    for (Vec2 w : {el[left].start, el[left].end}) {
      if ((w == el[right].start || w == el[right].end) && distance(e.bis.curve.at(e.bis.curve.param(w)), w) <= slack) {
        consider(w, 0.0, -1);
      }
    }
    if (!std::isfinite(best)) {
      return fail("branch of elements " + std::to_string(right) + " and " + std::to_string(left) + " has no end", x0);
    }
    e.t_from = t0;
    int to = findNode(bx);
    if (to < 0) {
      Node m;
      m.x = bx;
      m.r = br;
      m.order = aroundPoint(bx, br, left, right, bg);
      m.attached.assign(m.order.size(), 0);
      to = addNode(std::move(m));
      for (int s = 0; s < static_cast<int>(nodes[to].order.size()); ++s) jobs.push_back({to, s});
    }
    e.to = to;
    e.t_to = e.bis.curve.param(nodes[to].x);
    // Arriving, the edge is the one from `left` to `right` counter-clockwise around the end node.
    Node& m = nodes[to];
    const int km = static_cast<int>(m.order.size());
    int found = -1;
    for (int s = 0; s < km; ++s) {
      if (m.order[s] == left && m.order[(s + 1) % km] == right) found = s;
    }
    if (found < 0 || m.attached[found]) {
      std::ostringstream os;
      os << "branch of elements " << right << " and " << left << " arrives at a branch point that "
         << (found < 0 ? "does not have them adjacent" : "already has that branch") << " (its elements";
      for (int x : m.order) os << " " << x;
      os << ")";
      return fail(os.str(), m.x);
    }
    m.attached[found] = 1;
    nodes[from].attached[slot] = 1;
    if (e.bis.curve.kind != MaCurve::Kind::Line) {
      // Conic parameters are angles: keep t_to on the travelled side of t_from.
      e.t_to = e.t_from + dir * best;
    }
    edges.push_back(e);
  }

  void fail(const std::string& what, Vec2 at) {
    if (!error.empty()) return;
    std::ostringstream os;
    os << what << ", near (" << at.x << ", " << at.y << ")";
    error = os.str();
  }

  // Boundary vertices: one node per vertex of a loop, with the edges that start there.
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
        n.order = {nx.next, p.next, i};
        n.attached = {0, 0, 1};
      } else {
        if (p.next == i) continue;  // a full circle has no vertex
        n.order = {p.next, i};
        n.attached = {0, 1};
      }
      const int id = addNode(std::move(n));
      for (int s = 0; s < static_cast<int>(nodes[id].order.size()); ++s) {
        if (!nodes[id].attached[s]) jobs.push_back({id, s});
      }
    }
  }

  void run() {
    startNodes();
    while (!jobs.empty() && error.empty()) {
      const Job j = jobs.front();
      jobs.pop_front();
      if (!nodes[j.node].attached[j.slot]) trace(j.node, j.slot);
    }
  }
};

}  // namespace

MedialAxis computeMedialAxis(const Shape& input, const MatParams& params) {
  const Shape shape = normalize(input);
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
  const double tol = std::max(params.merge_tolerance, 1e-14) * (diag > 0 ? diag : 1.0);
  Tracer tracer(elements, diag, tol);
  tracer.run();
  if (!tracer.error.empty()) {
    out.error = tracer.error;
    return out;
  }
  mat::Diagram d;
  for (const auto& n : tracer.nodes) d.nodes.push_back({n.x, n.r, n.order, n.boundary});
  for (const auto& e : tracer.edges) d.edges.push_back(e);
  return mat::assemble(std::move(elements), d, tol, params);
}

}  // namespace matmesh
