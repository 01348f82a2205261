// The offset contours at one distance h as a standalone SVG picture: each domain's boundary and its
// contours (offsetContours, paper 3.2) as exact paths, lines as lines and arcs as SVG arcs, y up as in
// the input (the picture is mirrored into SVG's y-down frame).
#pragma once

#include <string>
#include <vector>

#include "scene/mat_domain.hpp"

namespace matmesh::viewer {

/// The SVG document; `title` goes into its <title>. Domains with an error show their boundary only.
std::string offsetsToSvg(const std::vector<MatDomain>& domains, double h, const std::string& title);

}  // namespace matmesh::viewer
