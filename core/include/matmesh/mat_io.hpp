// Output of the medial axis transform (mat.hpp) for other programs and for reading by eye: the JSON
// document and the SVG picture written by `matmesh mat` (README, "matmesh mat"), drawn from the
// polylines of mat_sample.hpp.
#pragma once

#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>
#include <matmesh/mat_sample.hpp>

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace matmesh::io {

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

}  // namespace matmesh::io
