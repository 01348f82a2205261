// The node spacing of the fine mesh (Gursoy & Patrikalakis 1992, 4.2.1 and 4.2.3): "a fraction of the
// value of radius function is used as distance between inserted nodes", the largest radius function
// value of a subdomain being its local length scale. A vertex shared by several subdomains takes the
// finest of their spacings; the spacing is then limited so that it grows by at most (grading − 1) times
// the distance travelled along the decomposition's edges (a Dijkstra pass from every vertex at once), so
// neighbouring subdomains of very different scales do not meet with slivers.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "mesh_internal.hpp"

namespace matmesh::detail {

std::vector<double> vertexSpacing(const Decomposition& d, const MeshParams& params) {
  const size_t nv = d.vertices.size();
  std::vector<double> h(nv, std::numeric_limits<double>::infinity());
  auto lower = [&](int v, double value) {
    if (v >= 0) h[v] = std::min(h[v], value);
  };
  for (const Subdomain& s : d.subdomains) {
    const double spacing = params.size * s.length_scale;
    auto touch = [&](int edge) {
      if (edge < 0) return;
      lower(d.edges[edge].v0, spacing);
      lower(d.edges[edge].v1, spacing);
    };
    for (int b : s.boundary) touch(b);
    touch(s.rib_a);
    touch(s.rib_b);
    for (int f : s.far) touch(f >= 0 ? f : ~f);
  }
  if (params.max_size > 0)
    for (double& x : h) x = std::min(x, params.max_size);
  // A vertex no subdomain touches keeps the largest spacing found (it carries no nodes of its own).
  double largest = 0.0;
  for (double x : h)
    if (std::isfinite(x)) largest = std::max(largest, x);
  for (double& x : h) {
    if (!std::isfinite(x)) x = largest;
    x = std::max(x, 1e3 * d.tolerance);
  }
  // Grading: h[u] ≤ h[v] + (g − 1)·|uv| along every edge.
  std::vector<std::vector<std::pair<int, double>>> adjacent(nv);
  for (const auto& e : d.edges) {
    const double len = distance(d.vertices[e.v0].position, d.vertices[e.v1].position);
    adjacent[e.v0].push_back({e.v1, len});
    adjacent[e.v1].push_back({e.v0, len});
  }
  const double slope = std::max(params.grading - 1.0, 0.0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (size_t v = 0; v < nv; ++v) queue.push({h[v], static_cast<int>(v)});
  while (!queue.empty()) {
    const auto [value, v] = queue.top();
    queue.pop();
    if (value > h[v]) continue;
    for (const auto& [u, len] : adjacent[v]) {
      const double limit = value + slope * len;
      if (limit < h[u]) {
        h[u] = limit;
        queue.push({limit, u});
      }
    }
  }
  return h;
}

}  // namespace matmesh::detail
