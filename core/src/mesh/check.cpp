// The invariant checker of a fine mesh (mesh.hpp): what every test, fuzzer and `matmesh mesh --check`
// asserts: a conforming, valid triangulation of exactly the region, its boundary on the boundary.
#include <matmesh/mesh.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>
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
  // Each undirected edge: how many triangles use it in each direction.
  std::map<std::pair<int, int>, std::pair<int, int>> uses;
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
      auto& u = uses[{std::min(p, q), std::max(p, q)}];
      (p < q ? u.first : u.second)++;
    }
  }
  std::map<std::pair<int, int>, int> boundary;  // directed boundary edges
  for (const auto& e : mesh.boundary) boundary[{e.a, e.b}]++;
  size_t edges = 0, open_edges = 0;
  for (const auto& [key, u] : uses) {
    ++edges;
    if (u.first > 1 || u.second > 1) report("edge ", key.first, "-", key.second, ": in more than two triangles");
    if (u.first + u.second == 1) {
      ++open_edges;
      const auto directed = u.first == 1 ? key : std::pair{key.second, key.first};
      if (!boundary.count(directed))
        report("edge ", directed.first, "-", directed.second, ": on the mesh boundary but not a boundary edge");
    }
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
      if (off > tolerance) report("boundary node ", k, " is ", off, " off element ", e.element, " of loop ", e.loop);
    }
  }
  return problems;
}

}  // namespace matmesh
