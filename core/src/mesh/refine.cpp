// Local refinement by longest-edge bisection (Gursoy & Patrikalakis 1992, 4.1: "triangular elements can
// be bisected across their longest edge. This method allows generation of compatible meshes, and at the
// same time does not degrade the shape characteristics"), in Rivara's conforming form: to split a
// triangle, follow its longest-edge propagation path (LEPP) to a terminal edge, the longest edge of both
// triangles sharing it (or a boundary edge), and bisect that one; repeat until the triangle itself is
// split. Every bisection is conforming by construction. A boundary edge's new node is put on its
// boundary element (on the circle of an arc). Triangles keep their subdomain and element.
#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "../decompose/element_param.hpp"
#include "mesh_internal.hpp"

namespace matmesh::detail {

namespace {

uint64_t edgeKey(int a, int b) {
  return (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
}

class Bisector {
 public:
  Bisector(const MedialAxis& axis, Mesh& mesh, NodeMotion& motion)
      : axis_(axis), mesh_(mesh), motion_(motion) {
    buildNeighbours();
    for (int i = 0; i < static_cast<int>(mesh_.boundary.size()); ++i)
      boundary_[edgeKey(mesh_.boundary[i].a, mesh_.boundary[i].b)] = i;
    for (int i = 0; i < static_cast<int>(axis_.elements.size()); ++i)
      elements_[{axis_.elements[i].loop, axis_.elements[i].element}].push_back(i);
  }

  double longest(int t) const {
    const auto& v = mesh_.triangles[t];
    double l = 0.0;
    for (int k = 0; k < 3; ++k) l = std::max(l, distance(mesh_.nodes[v[k]], mesh_.nodes[v[(k + 1) % 3]]));
    return l;
  }

  /// Splits triangle t (through its LEPP) until its longest edge is at most `limit`.
  void refine(int t, double limit) {
    // Each step bisects one edge; t's own longest edge goes after at most the LEPP's length of steps.
    for (int guard = 0; guard < 256 && longest(t) > limit; ++guard) bisectTerminal(t);
  }

 private:
  const MedialAxis& axis_;
  Mesh& mesh_;
  NodeMotion& motion_;
  std::vector<std::array<int, 3>> nbr_;
  std::unordered_map<uint64_t, int> boundary_;
  std::map<std::pair<int, int>, std::vector<int>> elements_;

  int longestSide(int t) const {
    const auto& v = mesh_.triangles[t];
    int best = 0;
    double l = -1.0;
    for (int k = 0; k < 3; ++k) {
      const double len = distance(mesh_.nodes[v[k]], mesh_.nodes[v[(k + 1) % 3]]);
      if (len > l) {
        l = len;
        best = k;
      }
    }
    return best;
  }

  void buildNeighbours() {
    std::unordered_map<uint64_t, std::pair<int, int>> open;
    nbr_.assign(mesh_.triangles.size(), {-1, -1, -1});
    for (int t = 0; t < static_cast<int>(mesh_.triangles.size()); ++t) {
      for (int k = 0; k < 3; ++k) {
        const uint64_t key = edgeKey(mesh_.triangles[t][k], mesh_.triangles[t][(k + 1) % 3]);
        auto it = open.find(key);
        if (it == open.end()) {
          open.emplace(key, std::pair{t, k});
        } else {
          nbr_[t][k] = it->second.first;
          nbr_[it->second.first][it->second.second] = t;
          open.erase(it);
        }
      }
    }
  }

  int sideTo(int t, int u) const {
    for (int k = 0; k < 3; ++k)
      if (nbr_[t][k] == u) return k;
    return -1;
  }

  // Follows the longest edges from t to a terminal edge and bisects it.
  void bisectTerminal(int t) {
    for (size_t steps = 0; steps <= mesh_.triangles.size(); ++steps) {
      const int k = longestSide(t);
      const int u = nbr_[t][k];
      if (u < 0 || longestSide(u) == sideTo(u, t)) {
        bisect(t, k);
        return;
      }
      t = u;
    }
  }

  Vec2 boundaryMidpoint(const MeshBoundaryEdge& e) const {
    const Vec2 a = mesh_.nodes[e.a], b = mesh_.nodes[e.b];
    Vec2 mid = 0.5 * (a + b);
    auto it = elements_.find({e.loop, e.element});
    if (it == elements_.end()) return mid;
    int best = -1;
    double best_d = 0.0;
    for (int i : it->second) {
      const MatElement& el = axis_.elements[i];
      if (el.kind == MatElement::Kind::ReflexVertex) continue;
      const double dd = distanceTo(el, a) + distanceTo(el, b);
      if (best < 0 || dd < best_d) {
        best = i;
        best_d = dd;
      }
    }
    if (best < 0 || axis_.elements[best].kind != MatElement::Kind::Arc) return mid;
    const MatElement& el = axis_.elements[best];
    const double ua = footParam(el, a), ub = footParam(el, b);
    return elementPoint(el, 0.5 * (ua + ub));
  }

  // Bisects edge k of t (and of its neighbour across it) at its midpoint.
  void bisect(int t, int k) {
    auto& tris = mesh_.triangles;
    const int a = tris[t][k], b = tris[t][(k + 1) % 3], c = tris[t][(k + 2) % 3];
    const int u = nbr_[t][k];
    const auto bit = u < 0 ? boundary_.find(edgeKey(a, b)) : boundary_.end();
    Vec2 mid = 0.5 * (mesh_.nodes[a] + mesh_.nodes[b]);
    if (bit != boundary_.end()) mid = boundaryMidpoint(mesh_.boundary[bit->second]);
    const int m = static_cast<int>(mesh_.nodes.size());
    mesh_.nodes.push_back(mid);
    const bool inside = u >= 0 && mesh_.triangle_subdomain[u] == mesh_.triangle_subdomain[t];
    // An edge between two triangles of one subdomain is inside it: its midpoint moves freely. One on a
    // subdomain's side stays (it is on the chord of the side, not on the side itself).
    motion_.add(inside ? NodeFreedom::Free : NodeFreedom::Fixed);
    const int n_bc = nbr_[t][(k + 1) % 3];
    // t = (a, m, c), t2 = (m, b, c)
    const int t2 = addTriangle({m, b, c}, t);
    tris[t] = {a, m, c};
    int u2 = -1;
    if (u >= 0) {
      const int j = sideTo(u, t);  // u = (b, a, d) from its side j
      const int d = tris[u][(j + 2) % 3];
      const int n_ad = nbr_[u][(j + 1) % 3];
      u2 = addTriangle({m, a, d}, u);
      tris[u] = {b, m, d};
      // u = (b, m, d): sides b-m (t2), m-d (u2), d-b (unchanged)
      const int n_db = nbr_[u][(j + 2) % 3];
      nbr_[u] = {t2, u2, n_db};
      nbr_[u2] = {t, -1, n_ad};  // (m, a): t; (a, d): n_ad; (d, m): u
      nbr_[u2][1] = n_ad;
      nbr_[u2][2] = u;
      if (n_ad >= 0) nbr_[n_ad][sideTo(n_ad, u)] = u2;
    }
    // t = (a, m, c): a-m (u2 or -1), m-c (t2), c-a (unchanged); t2 = (m, b, c): m-b (u), b-c, c-m (t)
    const int n_ca = nbr_[t][(k + 2) % 3];
    nbr_[t] = {u2, t2, n_ca};
    nbr_[t2] = {u, n_bc, t};
    if (n_bc >= 0) nbr_[n_bc][sideTo(n_bc, t)] = t2;
    if (bit != boundary_.end()) {
      // The boundary edge a → b (domain on the left) becomes a → m and m → b.
      const int index = bit->second;
      boundary_.erase(bit);
      MeshBoundaryEdge second = mesh_.boundary[index];
      mesh_.boundary[index].b = m;
      second.a = m;
      mesh_.boundary.push_back(second);
      boundary_[edgeKey(mesh_.boundary[index].a, m)] = index;
      boundary_[edgeKey(m, second.b)] = static_cast<int>(mesh_.boundary.size()) - 1;
    }
  }

  int addTriangle(std::array<int, 3> v, int parent) {
    mesh_.triangles.push_back(v);
    mesh_.triangle_subdomain.push_back(mesh_.triangle_subdomain[parent]);
    mesh_.triangle_element.push_back(mesh_.triangle_element[parent]);
    nbr_.push_back({-1, -1, -1});
    return static_cast<int>(mesh_.triangles.size()) - 1;
  }
};

// Triangles of a target: for a loop or element, those with a node within `reach` of its boundary edges
// (found through a grid of the edges, cells of size reach); for a box, those whose centroid is inside.
class TargetZone {
 public:
  TargetZone(const Mesh& mesh, const RefineTarget& target) : mesh_(mesh), target_(target) {
    if (target.loop < 0) return;
    double total = 0.0;
    for (const auto& e : mesh.boundary) {
      if (e.loop != target.loop || (target.element >= 0 && e.element != target.element)) continue;
      edges_.push_back({mesh.nodes[e.a], mesh.nodes[e.b]});
      total += distance(mesh.nodes[e.a], mesh.nodes[e.b]);
    }
    if (edges_.empty()) return;
    reach_ = total / static_cast<double>(edges_.size());
    for (size_t i = 0; i < edges_.size(); ++i) {
      Box b;
      b.add(edges_[i].first - Vec2{reach_});
      b.add(edges_[i].second + Vec2{reach_});
      b.add(edges_[i].first + Vec2{reach_});
      b.add(edges_[i].second - Vec2{reach_});
      for (long x = cell(b.min.x); x <= cell(b.max.x); ++x)
        for (long y = cell(b.min.y); y <= cell(b.max.y); ++y) grid_[{x, y}].push_back(static_cast<int>(i));
    }
  }

  /// The spacing the mesh had at the target (the mean length of its boundary edges, or of the
  /// triangles' longest edges in the box), 0 when the target matches nothing.
  double spacing(const Bisector& bisector) const {
    if (target_.loop >= 0) return reach_;
    double total = 0.0;
    int count = 0;
    for (int t = 0; t < static_cast<int>(mesh_.triangles.size()); ++t) {
      if (!contains(t)) continue;
      total += bisector.longest(t);
      ++count;
    }
    return count > 0 ? total / count : 0.0;
  }

  bool contains(int t) const {
    const auto& v = mesh_.triangles[t];
    if (target_.loop < 0) {
      const Vec2 c = (mesh_.nodes[v[0]] + mesh_.nodes[v[1]] + mesh_.nodes[v[2]]) / 3.0;
      return c.x >= target_.box.min.x && c.x <= target_.box.max.x && c.y >= target_.box.min.y &&
             c.y <= target_.box.max.y;
    }
    for (int k : v) {
      const Vec2 p = mesh_.nodes[k];
      auto it = grid_.find({cell(p.x), cell(p.y)});
      if (it == grid_.end()) continue;
      for (int i : it->second)
        if (distanceToSegment(p, edges_[i].first, edges_[i].second) <= reach_) return true;
    }
    return false;
  }

 private:
  const Mesh& mesh_;
  const RefineTarget& target_;
  std::vector<std::pair<Vec2, Vec2>> edges_;
  double reach_ = 0.0;
  std::map<std::pair<long, long>, std::vector<int>> grid_;

  // A point's cell; an edge is listed in every cell its box grown by `reach` meets, so a node within
  // reach of it finds it in its own cell.
  long cell(double x) const { return static_cast<long>(std::floor(x / reach_)); }
};

}  // namespace

void refineMesh(const MedialAxis& axis, Mesh& mesh, NodeMotion& motion,
                const std::vector<RefineTarget>& targets) {
  Bisector bisector(axis, mesh, motion);
  for (const RefineTarget& target : targets) {
    const TargetZone zone(mesh, target);
    const double limit = target.factor * zone.spacing(bisector);
    if (!(limit > 0)) continue;
    // New triangles come at the end: sweep until a sweep splits nothing.
    for (int round = 0; round < 64; ++round) {
      const size_t before = mesh.triangles.size();
      for (size_t t = 0; t < mesh.triangles.size(); ++t)
        if (zone.contains(static_cast<int>(t)) && bisector.longest(static_cast<int>(t)) > limit)
          bisector.refine(static_cast<int>(t), limit);
      if (mesh.triangles.size() == before) break;
    }
  }
}

}  // namespace matmesh::detail
