// Fig. 12's kill-edge-vertex (4.2.2): a short MA branch, one much shorter than the radius at its ends,
// gives the subdomains on its two sides a far side of two nodes a sliver apart, whatever the node
// spacing. A curve approximated by many short lines and arcs has runs of them. Each is contracted to a
// point: its end vertices, and those of its short neighbours, merged at their centroid.
#include <algorithm>
#include <numeric>

#include "../geometry/segment_sweep.hpp"
#include "piece.hpp"

namespace matmesh::detail {

namespace {

struct Clusters {
  std::vector<int> parent;
  std::vector<std::vector<int>> members;  // of each root

  explicit Clusters(int n) : parent(n), members(n) {
    std::iota(parent.begin(), parent.end(), 0);
    for (int v = 0; v < n; ++v) members[v] = {v};
  }
  int find(int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
  void dissolve(int root) {
    for (int m : std::vector<int>(members[root])) {
      parent[m] = m;
      members[m] = {m};
    }
  }
};

Vec2 centroid(const Decomposition& d, const std::vector<int>& a, const std::vector<int>& b) {
  Vec2 sum{0.0};
  for (int v : a) sum += d.vertices[v].position;
  for (int v : b) sum += d.vertices[v].position;
  return sum / static_cast<double>(a.size() + b.size());
}

// A subdomain's sides as a polygon, curved sides sampled.
std::vector<Vec2> outline(const MedialAxis& axis, const Decomposition& d, const Subdomain& s) {
  std::vector<Vec2> ring;
  for (auto [edge, forward] : subdomainEdges(s)) {
    const DecompositionEdge& e = d.edges[edge];
    const int n = e.kind == DecompositionEdge::Kind::Segment ? 1 : 6;
    for (int k = 0; k < n; ++k) {
      const double u = static_cast<double>(k) / n;
      ring.push_back(edgePoint(axis, d, e, forward ? u : 1.0 - u));
    }
  }
  return ring;
}

double signedArea(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (size_t i = 0; i < ring.size(); ++i) twice += cross(ring[i], ring[(i + 1) % ring.size()]);
  return 0.5 * twice;
}

// Whether the polygon's sides meet anywhere but at the corners they share (segmentsMeet's sweep).
bool crossesItself(const std::vector<Vec2>& ring) {
  std::vector<std::pair<Vec2, Vec2>> sides;
  for (size_t i = 0; i < ring.size(); ++i)
    if (ring[i] != ring[(i + 1) % ring.size()]) sides.push_back({ring[i], ring[(i + 1) % ring.size()]});
  return segmentsMeet(sides);
}

// Whether a vertex on the sides of s is in a cluster.
bool moved(const Decomposition& d, Clusters& c, const Subdomain& s) {
  for (auto [edge, forward] : subdomainEdges(s))
    for (int v : {d.edges[edge].v0, d.edges[edge].v1})
      if (c.members[c.find(v)].size() > 1) return true;
  return false;
}

// The decomposition with every cluster contracted to its centroid: the branches from the moved
// vertices bent, the edges inside a cluster dropped (no subdomain on either side).
Decomposition contracted(const Decomposition& in, Clusters& c) {
  using Kind = DecompositionEdge::Kind;
  Decomposition d = in;
  const int nv = static_cast<int>(d.vertices.size()), ne = static_cast<int>(d.edges.size());
  std::vector<Vec2> shift(nv, Vec2{0.0});
  for (int root = 0; root < nv; ++root) {
    if (c.find(root) != root || c.members[root].size() < 2) continue;
    const Vec2 at = centroid(d, c.members[root], {});
    for (int v : c.members[root]) shift[v] = at - d.vertices[v].position;
  }
  std::vector<char> killed(ne, 0);
  for (int i = 0; i < ne; ++i) {
    DecompositionEdge& e = d.edges[i];
    if (e.left < 0 && e.right < 0) continue;
    const int r0 = c.find(e.v0), r1 = c.find(e.v1);
    if (r0 == r1 && c.members[r0].size() > 1) {
      killed[i] = 1;
      e.left = e.right = -1;
      d.rules.killed_short_branches++;
      continue;
    }
    if (e.kind == Kind::Branch) {
      e.shift0 += shift[e.v0];
      e.shift1 += shift[e.v1];
    }
    e.v0 = r0;
    e.v1 = r1;
  }
  for (int v = 0; v < nv; ++v) d.vertices[v].position += shift[v];
  for (Subdomain& s : d.subdomains) {
    const size_t before = s.far.size();
    std::erase_if(s.far, [&](int f) { return killed[f >= 0 ? f : ~f] != 0; });
    // Removed ribs from merged vertices to one foot are one column, and none where a rib is.
    std::vector<std::array<int, 2>> inner;
    for (int rib : {s.rib_a, s.rib_b})
      if (rib >= 0) inner.push_back({d.edges[rib].v0, d.edges[rib].v1});
    const size_t ribs = inner.size();
    for (auto [top, bottom] : s.inner) {
      const std::array<int, 2> column{c.find(top), bottom};
      if (std::find(inner.begin(), inner.end(), column) == inner.end()) inner.push_back(column);
    }
    inner.erase(inner.begin(), inner.begin() + static_cast<long>(ribs));
    s.inner = std::move(inner);
    if (s.far.size() == before) continue;
    s.rules |= static_cast<unsigned>(Rule::KilledShortBranch);
    s.sides = sideCount(s);
  }
  return d;
}

}  // namespace

void killShortBranches(const MedialAxis& axis, double R, Decomposition& d) {
  using Kind = DecompositionEdge::Kind;
  const int nv = static_cast<int>(d.vertices.size()), ne = static_cast<int>(d.edges.size());
  std::vector<std::pair<double, int>> short_edges;  // (length, edge), shortest first
  for (int i = 0; i < ne; ++i) {
    const DecompositionEdge& e = d.edges[i];
    if (e.kind != Kind::Branch || e.rib || (e.left < 0 && e.right < 0) || e.v0 == e.v1) continue;
    const DecompositionVertex &a = d.vertices[e.v0], &b = d.vertices[e.v1];
    if (!(a.r > 0 && b.r > 0)) continue;  // an end on the boundary stays where it is
    const double length = distance(a.position, b.position);
    if (length < R * std::max(a.r, b.r)) short_edges.push_back({length, i});
  }
  if (short_edges.empty()) return;
  std::sort(short_edges.begin(), short_edges.end());

  // Merge along the short branches while every vertex of a cluster stays within R/2 of its radius
  // of the cluster's centroid: the moved axis keeps its distance from the boundary.
  Clusters c(nv);
  for (const auto& [length, i] : short_edges) {
    const int a = c.find(d.edges[i].v0), b = c.find(d.edges[i].v1);
    if (a == b) continue;
    const Vec2 at = centroid(d, c.members[a], c.members[b]);
    bool near = true;
    for (const auto* group : {&c.members[a], &c.members[b]})
      for (int v : *group) near = near && distance(d.vertices[v].position, at) <= 0.5 * R * d.vertices[v].r;
    if (!near) continue;
    c.parent[b] = a;
    c.members[a].insert(c.members[a].end(), c.members[b].begin(), c.members[b].end());
    c.members[b].clear();
  }
  // A subdomain with no boundary (at a reflex vertex) needs a far side: keep its clusters apart.
  for (bool again = true; again;) {
    again = false;
    for (const Subdomain& s : d.subdomains) {
      if (!s.boundary.empty() || s.far.empty()) continue;
      bool collapses = true;
      for (int f : s.far) {
        const DecompositionEdge& e = d.edges[f >= 0 ? f : ~f];
        collapses = collapses && c.find(e.v0) == c.find(e.v1);
      }
      if (!collapses) continue;
      for (int f : s.far) {
        const int root = c.find(d.edges[f >= 0 ? f : ~f].v0);
        if (c.members[root].size() > 1) c.dissolve(root);
      }
      again = true;
    }
  }

  // Contract; where that makes a subdomain cross itself or squeezes it below half its area (a thin
  // one beside a cluster), keep the clusters round it apart and contract again.
  for (;;) {
    Decomposition out = contracted(d, c);
    bool dissolved = false;
    for (size_t s = 0; s < d.subdomains.size(); ++s) {
      if (!moved(d, c, d.subdomains[s])) continue;
      const std::vector<Vec2> after = outline(axis, out, out.subdomains[s]);
      if (signedArea(after) >= 0.5 * signedArea(outline(axis, d, d.subdomains[s])) && !crossesItself(after))
        continue;
      for (auto [edge, forward] : subdomainEdges(d.subdomains[s])) {
        for (int v : {d.edges[edge].v0, d.edges[edge].v1}) {
          const int root = c.find(v);
          if (c.members[root].size() > 1) {
            c.dissolve(root);
            dissolved = true;
          }
        }
      }
    }
    if (!dissolved) {
      d = std::move(out);
      return;
    }
  }
}

}  // namespace matmesh::detail
