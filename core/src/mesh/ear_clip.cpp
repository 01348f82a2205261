// The fallback triangulation of a subdomain whose strips fold over (a long thin subdomain whose far side
// bends more than its straight columns can follow): its boundary polygon, the nodes already on its
// sides, cut into triangles by clipping ears, the best-shaped ear first. The sides' nodes are shared
// with the neighbours, so the mesh stays conforming; the improvement passes then flip and smooth.
#include <algorithm>
#include <queue>

#include "mesh_internal.hpp"

namespace matmesh::detail {

namespace {

// Whether p lies in the closed triangle abc (counter-clockwise).
bool inTriangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

}  // namespace

std::vector<std::array<int, 3>> clipEars(const std::vector<Vec2>& polygon) {
  const int n = static_cast<int>(polygon.size());
  std::vector<std::array<int, 3>> out;
  if (n < 3) return out;
  std::vector<int> prev(n), next(n), stamp(n, 0);
  std::vector<char> gone(n, 0);
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  // An ear: convex at i, and no other remaining vertex in the triangle (a vertex at the same place as
  // a corner, a node shared by two sides of a pinched polygon, does not block).
  auto isEar = [&](int i) {
    const Vec2 a = polygon[prev[i]], b = polygon[i], c = polygon[next[i]];
    if (orient(a, b, c) <= 0) return false;
    for (int v = next[next[i]]; v != prev[i]; v = next[v]) {
      const Vec2 p = polygon[v];
      if (p == a || p == b || p == c) continue;
      if (inTriangle(p, a, b, c)) return false;
    }
    return true;
  };
  using Candidate = std::pair<double, std::pair<int, int>>;  // quality, (vertex, stamp)
  std::priority_queue<Candidate> ears;
  auto consider = [&](int i) {
    ++stamp[i];
    if (isEar(i)) ears.push({radiusRatio(polygon[prev[i]], polygon[i], polygon[next[i]]), {i, stamp[i]}});
  };
  for (int i = 0; i < n; ++i) consider(i);
  int left = n;
  while (left > 3) {
    if (ears.empty()) {
      // Removing a vertex can unblock an ear elsewhere; look again once before giving up.
      for (int i = 0; i < n; ++i)
        if (!gone[i]) consider(i);
      if (ears.empty()) return {};
    }
    const auto [quality, id] = ears.top();
    ears.pop();
    const int i = id.first;
    if (gone[i] || id.second != stamp[i]) continue;
    out.push_back({prev[i], i, next[i]});
    gone[i] = 1;
    next[prev[i]] = next[i];
    prev[next[i]] = prev[i];
    --left;
    consider(prev[i]);
    consider(next[i]);
  }
  int i = 0;
  while (gone[i]) ++i;
  if (orient(polygon[prev[i]], polygon[i], polygon[next[i]]) <= 0) return {};
  out.push_back({prev[i], i, next[i]});
  return out;
}

}  // namespace matmesh::detail
