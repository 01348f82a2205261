// Mesh improvement (Gursoy & Patrikalakis 1992, 4.1 and 4.2.4: "an iterative process in which the
// position of an interior node is incrementally changed by averaging its coordinates and the
// coordinates of all adjacent nodes"), guarded so that it never makes a bad triangle worse: a node's
// move is kept only when no incident triangle inverts and either the worst incident radius ratio rises
// or none falls below min(the worst, 1/2) while their mean rises (Around::betterThan). Each
// pass first flips the edges between two triangles of the same subdomain that are not locally Delaunay
// (the strips' diagonals are chosen one strip at a time; a flip across a strip's side evens out their
// differing node counts), so the mesh stays conforming along the subdomains' sides and every triangle
// stays in its subdomain.
#include <algorithm>
#include <cmath>

#include "mesh_internal.hpp"

namespace matmesh::detail {

namespace {

// Neighbour across edge k (nodes k, k+1) of every triangle, -1 on the mesh boundary.
std::vector<std::array<int, 3>> triangleNeighbours(const Mesh& mesh) {
  struct Side {
    int a, b, triangle, k;
  };
  std::vector<Side> sides;
  sides.reserve(3 * mesh.triangles.size());
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), t, k});
    }
  }
  std::sort(sides.begin(), sides.end(),
            [](const Side& x, const Side& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  std::vector<std::array<int, 3>> nbr(mesh.triangles.size(), {-1, -1, -1});
  for (size_t i = 0; i + 1 < sides.size(); ++i) {
    if (sides[i].a == sides[i + 1].a && sides[i].b == sides[i + 1].b) {
      nbr[sides[i].triangle][sides[i].k] = sides[i + 1].triangle;
      nbr[sides[i + 1].triangle][sides[i + 1].k] = sides[i].triangle;
      ++i;
    }
  }
  return nbr;
}

int sideOf(const std::array<int, 3>& nbr, int t) {
  for (int k = 0; k < 3; ++k)
    if (nbr[k] == t) return k;
  return -1;
}

// Whether d lies inside the circumcircle of the counter-clockwise triangle (a, b, c), clearly: the
// opposite angles at c and d of edge ab sum to more than π. The in-circle determinant about d, against
// a threshold relative to the terms' size (a cocircular square is left alone, not flipped back and
// forth by rounding).
bool insideCircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const Vec2 ad = a - d, bd = b - d, cd = c - d;
  const double la = dot(ad, ad), lb = dot(bd, bd), lc = dot(cd, cd);
  const double det = la * cross(bd, cd) + lb * cross(cd, ad) + lc * cross(ad, bd);
  const double size = la * std::abs(cross(bd, cd)) + lb * std::abs(cross(cd, ad)) + lc * std::abs(cross(ad, bd));
  return det > 1e-9 * size;
}

int flipEdges(Mesh& mesh, std::vector<std::array<int, 3>>& nbr, int rounds) {
  auto& tris = mesh.triangles;
  int flips = 0;
  for (int round = 0; round < rounds; ++round) {
    int this_round = 0;
    for (int t = 0; t < static_cast<int>(tris.size()); ++t) {
      for (int k = 0; k < 3; ++k) {
        const int u = nbr[t][k];
        if (u < 0 || u < t || mesh.triangle_subdomain[u] != mesh.triangle_subdomain[t]) continue;
        const int a = tris[t][k], b = tris[t][(k + 1) % 3], c = tris[t][(k + 2) % 3];
        const int m = sideOf(nbr[u], t);
        const int d = tris[u][(m + 2) % 3];
        const Vec2 pa = mesh.nodes[a], pb = mesh.nodes[b], pc = mesh.nodes[c], pd = mesh.nodes[d];
        if (!insideCircle(pa, pb, pc, pd)) continue;
        if (!(cross(pd - pa, pc - pa) > 0) || !(cross(pb - pd, pc - pd) > 0)) continue;  // not convex
        const int n_ad = nbr[u][(m + 1) % 3], n_db = nbr[u][(m + 2) % 3];
        const int n_bc = nbr[t][(k + 1) % 3], n_ca = nbr[t][(k + 2) % 3];
        tris[t] = {a, d, c};
        tris[u] = {d, b, c};
        nbr[t] = {n_ad, u, n_ca};
        nbr[u] = {n_db, n_bc, t};
        if (n_ad >= 0) nbr[n_ad][sideOf(nbr[n_ad], u)] = t;
        if (n_bc >= 0) nbr[n_bc][sideOf(nbr[n_bc], t)] = u;
        ++this_round;
        break;  // triangle t changed: its other edges are looked at in the next round
      }
    }
    flips += this_round;
    if (this_round == 0) break;
  }
  return flips;
}

// Node → incident triangles, compressed.
struct Incidence {
  std::vector<int> start, triangles;
};
Incidence incidence(const Mesh& mesh) {
  Incidence inc;
  inc.start.assign(mesh.nodes.size() + 1, 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) inc.start[v + 1]++;
  for (size_t i = 1; i < inc.start.size(); ++i) inc.start[i] += inc.start[i - 1];
  inc.triangles.resize(inc.start.back());
  std::vector<int> fill(inc.start.begin(), inc.start.end() - 1);
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
    for (int v : mesh.triangles[t]) inc.triangles[fill[v]++] = t;
  return inc;
}

// The worst and the mean radius ratio of the triangles round node v were it at `at`; a worst of −1
// when one would invert.
struct Around {
  double worst = 1.0, mean = 0.0;
  // A move is kept when the worst triangle round the node gets better, or when none of them drops
  // below min(its worst, kFloor) and their mean gets better: a node held by one fair triangle still
  // evens out the rest, and a bad triangle never gets worse.
  static constexpr double kFloor = 0.5;
  bool betterThan(const Around& o) const {
    return worst > o.worst || (worst >= std::min(o.worst, kFloor) && mean > o.mean + 1e-12);
  }
};

Around around(const Mesh& mesh, const Incidence& inc, int v, Vec2 at) {
  Around a;
  for (int i = inc.start[v]; i < inc.start[v + 1]; ++i) {
    const auto& t = mesh.triangles[inc.triangles[i]];
    Vec2 p[3];
    for (int k = 0; k < 3; ++k) p[k] = t[k] == v ? at : mesh.nodes[t[k]];
    if (!(cross(p[1] - p[0], p[2] - p[0]) > 0)) return {-1.0, 0.0};
    const double q = radiusRatio(p[0], p[1], p[2]);
    a.worst = std::min(a.worst, q);
    a.mean += q;
  }
  a.mean /= static_cast<double>(inc.start[v + 1] - inc.start[v]);
  return a;
}

// One sweep of guarded Laplacian smoothing over the free nodes, and of the sliding ones along their
// edges: a sliding node goes to where the tangent of its edge brings it nearest the neighbours' mean,
// never past half-way to a neighbour on the edge.
void laplacian(Mesh& mesh, NodeMotion& motion, const EdgeCurve& curve) {
  const Incidence inc = incidence(mesh);
  for (int v = 0; v < static_cast<int>(mesh.nodes.size()); ++v) {
    const NodeFreedom freedom = motion.freedom[v];
    if (freedom == NodeFreedom::Fixed || inc.start[v] == inc.start[v + 1]) continue;
    // The mean of the neighbours, each counted once per incident triangle edge (twice inside).
    Vec2 sum{0.0};
    int count = 0;
    for (int i = inc.start[v]; i < inc.start[v + 1]; ++i) {
      for (int w : mesh.triangles[inc.triangles[i]]) {
        if (w == v) continue;
        sum += mesh.nodes[w];
        ++count;
      }
    }
    Vec2 target = sum / static_cast<double>(count);
    double u = 0.0;
    if (freedom == NodeFreedom::Slide) {
      Slide& s = motion.slide[v];
      auto paramOf = [&](int w, double end) {
        return motion.freedom[w] == NodeFreedom::Slide && motion.slide[w].edge == s.edge ? motion.slide[w].u
                                                                                         : end;
      };
      const double lo = paramOf(s.prev, 0.0), hi = paramOf(s.next, 1.0);
      const double delta = 1e-3 * (hi - lo);
      const Vec2 tangent = (curve(s.edge, s.u + delta) - curve(s.edge, s.u - delta)) / (2 * delta);
      const double t2 = dot(tangent, tangent);
      if (!(t2 > 0)) continue;
      u = s.u + dot(target - mesh.nodes[v], tangent) / t2;
      u = std::clamp(u, s.u - 0.5 * (s.u - lo), s.u + 0.5 * (hi - s.u));
      target = curve(s.edge, u);
    }
    // The whole step, else half of it, else a quarter: a node against a bad neighbour still moves.
    const Around before = around(mesh, inc, v, mesh.nodes[v]);
    const Vec2 from = mesh.nodes[v];
    const double from_u = freedom == NodeFreedom::Slide ? motion.slide[v].u : 0.0;
    for (double step : {1.0, 0.5, 0.25}) {
      const double try_u = from_u + step * (u - from_u);
      const Vec2 at =
          freedom == NodeFreedom::Slide ? curve(motion.slide[v].edge, try_u) : from + step * (target - from);
      if (around(mesh, inc, v, at).betterThan(before)) {
        mesh.nodes[v] = at;
        if (freedom == NodeFreedom::Slide) motion.slide[v].u = try_u;
        break;
      }
    }
  }
}

}  // namespace

void improveMesh(Mesh& mesh, NodeMotion& motion, int passes, const EdgeCurve& curve) {
  if (passes <= 0) return;
  // Flips keep the neighbours up to date and smoothing moves no edge: found once.
  auto nbr = triangleNeighbours(mesh);
  for (int pass = 0; pass < passes; ++pass) {
    flipEdges(mesh, nbr, 8);
    laplacian(mesh, motion, curve);
  }
  flipEdges(mesh, nbr, 8);
}

}  // namespace matmesh::detail
