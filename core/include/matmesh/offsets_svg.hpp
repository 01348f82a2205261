// The offset contours at one distance h as a standalone SVG picture: each domain's boundary and its
// contours (offsetContours, paper 3.2) as exact paths, lines as lines and arcs as SVG arcs, y up as in
// the input (the picture is mirrored into SVG's y-down frame).
#pragma once

#include <matmesh/pipeline.hpp>

#include <string>
#include <vector>

namespace matmesh::io {

/// The SVG document of the regions' shapes (Region::shape) and the offset contours of their axes at h;
/// `title` goes into its <title>. Regions whose axis has an error (or none) show their boundary only.
std::string offsetsToSvg(const std::vector<pipeline::Region>& regions, double h, const std::string& title);

}  // namespace matmesh::io
