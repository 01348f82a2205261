// Shape measures of mesh triangles (mesh.hpp, DESIGN.md --stats): the radius ratio 2·r_in/r_circ, the
// quality the mesh writers report per cell and the smoothing of 4.2.4 of Gursoy & Patrikalakis (1992)
// improves.
#include <matmesh/mesh.hpp>

#include <algorithm>
#include <cmath>

namespace matmesh {

double radiusRatio(Vec2 a, Vec2 b, Vec2 c) {
  // r_in = 2A/P and r_circ = l0·l1·l2/(4A), so the ratio is 16·A²/(P·l0·l1·l2): one square root per
  // side and none for the area, which comes from the cross product.
  const double l0 = distance(b, c), l1 = distance(c, a), l2 = distance(a, b);
  const double twice_area = std::abs(cross(b - a, c - a));
  const double denominator = (l0 + l1 + l2) * l0 * l1 * l2;
  if (!(denominator > 0.0) || !std::isfinite(denominator)) return 0.0;
  // Rounding can lift an equilateral triangle a hair above 1.
  return std::min(1.0, 4.0 * twice_area * twice_area / denominator);
}

}  // namespace matmesh
