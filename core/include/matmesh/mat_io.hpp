// Output of the medial axis transform (mat.hpp) for other programs and for reading by eye: the JSON
// document and the SVG picture written by `matmesh mat` (README, "matmesh mat"), and the polylines they
// are drawn from (MA branches with their radius function, Voronoi region boundaries).
#pragma once

#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>

#include <glm/vec3.hpp>
#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace matmesh::io {

/// Chord tolerance of the sampled curves, relative to the domain's bounding-box diagonal.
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

/// The medial axes of the domains (regions) of one file as one JSON document, all indices global
/// (domain 0's elements first, then domain 1's, ...) and every entry naming its domain (schema in the
/// README). Curves are sampled within kMatSampleTolerance of each domain's diagonal. Every axis must be
/// without error (std::invalid_argument otherwise).
nlohmann::json matToJson(const std::vector<MedialAxis>& domains, const std::string& file,
                         double threshold_angle_deg);

/// A standalone SVG picture of the same: boundary, Voronoi regions, MA branches coloured by their radius
/// function, Voronoi edges, branch points by kind, and legends. y points up as in the input. `title` is
/// shown in the picture's <title>. Every axis must be without error (std::invalid_argument otherwise).
std::string matToSvg(const std::vector<MedialAxis>& domains, const std::string& title);

/// Writes `text` to `path` through a temporary file (`path` + ".part") renamed into place, so a failure
/// leaves no half-written file; throws Error("PATH: cannot write …").
void writeFile(const std::string& path, const std::string& text);

}  // namespace matmesh::io
