// The invariant checker of a fine mesh (mesh.hpp): what every test, fuzzer and `matmesh mesh --check`
// asserts: a conforming, valid triangulation of exactly the region, its boundary on the boundary.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <matmesh/mesh.hpp>
#include <sstream>

namespace matmesh {

std::vector<std::string> checkMesh(const Mesh& mesh, const Shape& shape, double tolerance,
                                   double area_tolerance) {
  std::vector<std::string> problems;
  auto report = [&](auto&&... parts) {
    if (problems.size() >= 20) return;  // the first few say enough
    std::ostringstream os;
    (os << ... << parts);
    problems.push_back(os.str());
  };
  const int n = static_cast<int>(mesh.nodes.size());
  const size_t nt = mesh.triangles.size();
  if (mesh.triangle_subdomain.size() != nt || mesh.triangle_element.size() != nt)
    report("per-triangle tags: ", mesh.triangle_subdomain.size(), " subdomains and ",
           mesh.triangle_element.size(), " elements for ", nt, " triangles");
  // Areas about a point of the mesh, not the origin: a drawing far from it would lose digits.
  const Vec2 origin = n > 0 ? mesh.nodes[0] : Vec2{0.0};
  double area = 0.0;
  // Every triangle side as (low node, high node, forward), sorted: equal keys are one edge. A sort
  // rather than a map: the pipeline checks every mesh it makes, millions of triangles among them.
  struct Side {
    uint64_t key;
    bool forward;
    bool operator<(const Side& o) const { return key != o.key ? key < o.key : forward < o.forward; }
  };
  auto keyOf = [](int p, int q) {
    return (static_cast<uint64_t>(std::min(p, q)) << 32) | static_cast<uint32_t>(std::max(p, q));
  };
  std::vector<Side> sides;
  sides.reserve(3 * nt);
  for (size_t t = 0; t < nt; ++t) {
    const auto& v = mesh.triangles[t];
    bool in_range = true;
    for (int k : v) in_range = in_range && k >= 0 && k < n;
    if (!in_range || v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      report("triangle ", t, ": bad nodes");
      continue;
    }
    const Vec2 a = mesh.nodes[v[0]], b = mesh.nodes[v[1]], c = mesh.nodes[v[2]];
    const double twice = cross(b - a, c - a);  // already relative to a
    if (!(twice > 0)) report("triangle ", t, ": inverted or degenerate (signed area ", 0.5 * twice, ")");
    area += 0.5 * twice;
    for (int k = 0; k < 3; ++k) {
      const int p = v[k], q = v[(k + 1) % 3];
      sides.push_back({keyOf(p, q), p < q});
    }
  }
  std::sort(sides.begin(), sides.end());
  std::vector<uint64_t> boundary;  // directed boundary edges, as key * 2 + forward
  boundary.reserve(mesh.boundary.size());
  for (const auto& e : mesh.boundary) boundary.push_back(keyOf(e.a, e.b) * 2 + (e.a < e.b));
  std::sort(boundary.begin(), boundary.end());
  size_t edges = 0, open_edges = 0;
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    int forward = 0, backward = 0;
    for (; j < sides.size() && sides[j].key == sides[i].key; ++j) (sides[j].forward ? forward : backward)++;
    ++edges;
    const int lo = static_cast<int>(sides[i].key >> 32), hi = static_cast<int>(sides[i].key & 0xffffffffu);
    if (forward > 1 || backward > 1) report("edge ", lo, "-", hi, ": in more than two triangles");
    if (forward + backward == 1) {
      ++open_edges;
      if (!std::binary_search(boundary.begin(), boundary.end(), sides[i].key * 2 + (forward == 1)))
        report("edge ", forward ? lo : hi, "-", forward ? hi : lo,
               ": on the mesh boundary but not a boundary edge");
    }
    i = j;
  }
  if (open_edges != mesh.boundary.size())
    report(mesh.boundary.size(), " boundary edges for ", open_edges, " edges in one triangle");
  // Euler characteristic of a disc with holes: V − E + F = 1 − holes (the nodes used by triangles).
  std::vector<char> used(n, 0);
  for (const auto& t : mesh.triangles)
    for (int k : t)
      if (k >= 0 && k < n) used[k] = 1;
  const long v_count = std::count(used.begin(), used.end(), 1);
  const long euler = v_count - static_cast<long>(edges) + static_cast<long>(nt);
  if (euler != 1 - static_cast<long>(shape.holes.size()))
    report("Euler characteristic ", euler, ", expected ", 1 - static_cast<long>(shape.holes.size()));
  // The shape's element a boundary edge names, or null when there is none.
  auto elementOf = [&](const MeshBoundaryEdge& e) -> const Element* {
    if (e.loop < 0 || e.loop > static_cast<int>(shape.holes.size())) return nullptr;
    const Loop& loop = e.loop == 0 ? shape.outer : shape.holes[e.loop - 1];
    if (e.element < 0 || e.element >= static_cast<int>(loop.elements.size())) return nullptr;
    return &loop.elements[e.element];
  };
  // The triangles must cover exactly the polygon of the boundary edges, and that polygon differs from
  // the region only by the segments between the chords and the arcs they cut.
  double polygon = 0.0, chord_error = 0.0;
  for (const auto& e : mesh.boundary) {
    if (e.a < 0 || e.a >= n || e.b < 0 || e.b >= n) continue;
    polygon += 0.5 * cross(mesh.nodes[e.a] - origin, mesh.nodes[e.b] - origin);
    const Element* el = elementOf(e);
    if (const Arc* arc = el ? std::get_if<Arc>(el) : nullptr) {
      const double half = std::min(1.0, 0.5 * distance(mesh.nodes[e.a], mesh.nodes[e.b]) / arc->radius);
      const double theta = 2 * std::asin(half);
      chord_error += 0.5 * arc->radius * arc->radius * (theta - std::sin(theta));
    }
  }
  const double expected = shape.area();
  if (std::abs(area - polygon) > area_tolerance * std::abs(expected))
    report("mesh area ", area, ", the boundary polygon's is ", polygon);
  if (std::abs(polygon - expected) > area_tolerance * std::abs(expected) + 1.000001 * chord_error)
    report("mesh area ", area, ", the region's is ", expected, " (chord error at most ", chord_error, ")");
  for (const auto& e : mesh.boundary) {
    const Element* el = elementOf(e);
    if (!el) {
      report("boundary edge ", e.a, "-", e.b, " names element ", e.element, " of loop ", e.loop,
             ", which does not exist");
      continue;
    }
    for (int k : {e.a, e.b}) {
      if (k < 0 || k >= n) continue;
      const double off = distanceTo(*el, mesh.nodes[k]);
      if (off > tolerance)
        report("boundary node ", k, " is ", off, " off element ", e.element, " of loop ", e.loop);
    }
  }
  return problems;
}

}  // namespace matmesh
