// Approximation of free-form curves by lines and circular arcs (biarcs), paper 3.2 and its reference
// [38]: the MAT needs lines, arcs and reflex vertices only.
#pragma once

#include <matmesh/shape.hpp>
#include <matmesh/validate.hpp>

namespace matmesh {

/// Default curve tolerance, relative to the shape's bounding-box diagonal.
constexpr double kDefaultCurveTolerance = 1e-4;

/// Lines and arcs within Hausdorff distance `tolerance` (absolute) of the curve, from its start to its
/// end, tangent-continuous wherever the curve is (G1 joints inside smooth spans, breaks kept at
/// corners), with few pieces. Degenerate (collinear) spans become lines. A turn within a tenth of the
/// tolerance (a cusp, a near-cusp's tip) counts as a corner. Tolerances below 1e-10 of the curve's size
/// (or not positive) are raised to that; a curve failing check() gives its end control points' chord.
std::vector<Element> approximateCurve(const Nurbs& curve, double tolerance);

/// The finest tolerance approximateCurves refines to, relative to the shape's bounding-box diagonal.
constexpr double kMinRefinedTolerance = 1e-8;

/// Every curve of every loop replaced by its approximation; lines and arcs are kept. `tolerance` is
/// relative to the shape's bounding-box diagonal. A valid shape stays valid: where the approximation
/// of a spike or a gap narrower than the tolerance would cross itself or touch another loop, the curves
/// are approximated ten times finer, down to kMinRefinedTolerance. `issues`, when given, gets what
/// validate finds in the result where curves were approximated (curves crossing or touching within the
/// join tolerance stay invalid however finely approximated); a shape without curves is returned as it
/// is, unchecked.
Shape approximateCurves(const Shape& shape, double tolerance = kDefaultCurveTolerance,
                        std::vector<Issue>* issues = nullptr);

}  // namespace matmesh
