// Shape measures of triangles and meshes (mesh.hpp, DESIGN.md --stats): angles and the radius ratio
// 2·r_in/r_circ, which is 1 for an equilateral triangle and 0 for a degenerate one.
#include <algorithm>
#include <cmath>
#include <matmesh/mesh.hpp>

#include "mesh_internal.hpp"

namespace matmesh {

namespace {

// The three angles from the side lengths (law of cosines, clamped against rounding).
std::array<double, 3> angles(Vec2 a, Vec2 b, Vec2 c) {
  const double la = distance(b, c), lb = distance(c, a), lc = distance(a, b);
  auto at = [](double opposite, double s1, double s2) {
    if (s1 == 0 || s2 == 0) return 0.0;
    return std::acos(std::clamp((s1 * s1 + s2 * s2 - opposite * opposite) / (2 * s1 * s2), -1.0, 1.0));
  };
  return {at(la, lb, lc), at(lb, lc, la), at(lc, la, lb)};
}

}  // namespace

double detail::maxAngle(Vec2 a, Vec2 b, Vec2 c) {
  const auto t = angles(a, b, c);
  return std::max({t[0], t[1], t[2]});
}

double radiusRatio(Vec2 a, Vec2 b, Vec2 c) {
  // r_in = 2A / perimeter, r_circ = la·lb·lc / 4A: 2 r_in / r_circ = 16 A² / (perimeter · la·lb·lc).
  const double la = distance(b, c), lb = distance(c, a), lc = distance(a, b);
  const double area = 0.5 * std::abs(cross(b - a, c - a));  // either orientation: inversion is the checker's
  const double denominator = (la + lb + lc) * la * lb * lc;
  if (!(area > 0) || !(denominator > 0)) return 0.0;
  return std::min(1.0, 16.0 * area * area / denominator);
}

MeshQuality meshQuality(const Mesh& mesh) {
  MeshQuality q;
  q.nodes = mesh.nodes.size();
  q.triangles = mesh.triangles.size();
  if (mesh.triangles.empty()) return q;
  q.min_angle_deg = 180.0;
  q.min_radius_ratio = 1.0;
  double sum = 0.0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec2 a = mesh.nodes[tri[0]], b = mesh.nodes[tri[1]], c = mesh.nodes[tri[2]];
    for (double x : angles(a, b, c)) {
      q.min_angle_deg = std::min(q.min_angle_deg, x * 180.0 / kPi);
      q.max_angle_deg = std::max(q.max_angle_deg, x * 180.0 / kPi);
    }
    const double rr = radiusRatio(a, b, c);
    sum += rr;
    if (q.worst_triangle < 0 || rr < q.min_radius_ratio) {
      q.min_radius_ratio = rr;
      q.worst_triangle = static_cast<int>(t);
    }
    q.radius_ratio_histogram[std::min(9, static_cast<int>(rr * 10))]++;
    q.area += 0.5 * cross(b - a, c - a);
  }
  q.mean_radius_ratio = sum / static_cast<double>(mesh.triangles.size());
  return q;
}

}  // namespace matmesh
