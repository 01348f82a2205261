// Approximation of free-form curves by lines and circular arcs (biarcs), paper 3.2 and its reference
// [38]: the MAT needs lines, arcs and reflex vertices only.
#pragma once

#include <matmesh/shape.hpp>

namespace matmesh {

/// Default curve tolerance, relative to the shape's bounding-box diagonal.
constexpr double kDefaultCurveTolerance = 1e-4;

/// Lines and arcs within Hausdorff distance `tolerance` (absolute) of the curve, from its start to its
/// end, tangent-continuous wherever the curve is (G1 joints inside smooth spans, breaks kept at
/// corners), with few pieces. Degenerate (collinear) spans become lines. A turn within a tenth of the
/// tolerance (a cusp, a near-cusp's tip) counts as a corner. Tolerances below 1e-10 of the curve's size
/// (or not positive) are raised to that; a curve failing check() gives its end control points' chord.
std::vector<Element> approximateCurve(const Nurbs& curve, double tolerance);

/// Every curve of every loop replaced by its approximation within `tolerance` (relative to the shape's
/// bounding-box diagonal); lines and arcs are kept. The result is not checked: where the arcs of a spike
/// or a gap narrower than the tolerance cross, it is invalid (the preparation stage, pipeline.hpp's
/// approximateValid, refines until it is not).
Shape approximateCurves(const Shape& shape, double tolerance = kDefaultCurveTolerance);

}  // namespace matmesh
