// Polylines of the medial axis transform (mat.hpp) for drawing and measuring without the curve formulas:
// the MA branches and Voronoi edges (exact conic pieces, paper 3.1-3.2) with their radius function, and
// the boundaries of the Voronoi regions (3.3, 3.4). The viewer draws these and `matmesh mat` writes them.
#pragma once

#include <matmesh/mat.hpp>

#include <glm/vec3.hpp>

#include <vector>

namespace matmesh {

/// Chord tolerance of the sampled curves in `matmesh mat`'s output, relative to the domain's
/// bounding-box diagonal.
constexpr double kMatSampleTolerance = 1e-4;

/// Bounding box of an axis's boundary elements (tight for lines and arcs).
Box boundingBox(const MedialAxis& axis);

/// Samples (x, y, r) of a branch (MA branch or Voronoi edge) from its start to its end branch point: the
/// first and last samples are exactly those branch points (position and h), a line has only those two,
/// and a conic has enough that the polyline through them stays within `tolerance` (absolute) of the
/// exact curve. r is the radius function at each sample. A closed branch (no end points) is sampled
/// from t0 to t1. Tolerances below the axis's own (MedialAxis::tolerance, by default 1e-9 of the
/// bounding-box diagonal) are raised to that.
std::vector<glm::dvec3> sampleBranch(const MedialAxis& axis, int branch, double tolerance);

/// The boundary of a Voronoi region as a closed polygon (the first point is not repeated), counter-
/// clockwise with the region on its left: its element (arcs sampled within `tolerance`, a reflex vertex
/// is one point) followed by the branches of its half-edge cycle, sampled as in sampleBranch.
std::vector<Vec2> sampleRegion(const MedialAxis& axis, int region, double tolerance);

}  // namespace matmesh
