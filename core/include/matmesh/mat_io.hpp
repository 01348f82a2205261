// Output of the medial axis transform (mat.hpp) for other programs and for reading by eye: the JSON
// document and the SVG picture written by `matmesh mat` (README, "matmesh mat"), drawn from the
// polylines of mat_sample.hpp.
#pragma once

#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>
#include <matmesh/mat_sample.hpp>

#include <nlohmann/json_fwd.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace matmesh::io {

/// Which samples of the MA branches a JSON document carries (`matmesh mat --samples`): Full, all of
/// sampleBranch's; Ends, only its first and last (the branch points with their r); None, no "samples"
/// key. The regions' boundaries are written whole in each case.
enum class MatSamples { None, Ends, Full };

/// The medial axes of the domains (regions) of one file as one JSON document, all indices global
/// (domain 0's elements first, then domain 1's, ...) and every entry naming its domain (schema in the
/// README), streamed to `out` as one line and a newline: with Full samples, the bytes of
/// matToJson(...).dump() + "\n", without building the tree. Curves are sampled within
/// kMatSampleTolerance of each domain's diagonal. Every axis must be without error
/// (std::invalid_argument otherwise, before anything is written); a `file` that is not UTF-8 throws
/// nlohmann::json's type_error, as its dump() does.
void writeMatJson(std::ostream& out, const std::vector<MedialAxis>& domains, const std::string& file,
                  double threshold_angle_deg, MatSamples samples = MatSamples::Full);

/// The same document as a tree (writeMatJson's text parsed back), for programs that edit it.
nlohmann::json matToJson(const std::vector<MedialAxis>& domains, const std::string& file,
                         double threshold_angle_deg);

/// A standalone SVG picture of the same: boundary, Voronoi regions, MA branches coloured by their radius
/// function, Voronoi edges, branch points by kind, and legends. y points up as in the input. `title` is
/// shown in the picture's <title>. Every axis must be without error (std::invalid_argument otherwise).
std::string matToSvg(const std::vector<MedialAxis>& domains, const std::string& title);

}  // namespace matmesh::io
