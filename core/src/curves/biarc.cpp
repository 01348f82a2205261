// PLACEHOLDER: being written (issue 2).
#include <matmesh/approximate.hpp>
namespace matmesh {
std::vector<Element> approximateCurve(const Nurbs&, double) { return {}; }
Shape approximateCurves(const Shape& s, double) { return s; }
}  // namespace matmesh
