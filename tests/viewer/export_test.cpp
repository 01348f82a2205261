// The offset contours' SVG export: the boundary and every contour as exact paths (arcs as SVG arcs), y
// mirrored into SVG's frame, and the distance in the title.
#include <doctest/doctest.h>

#include <matmesh/offsets_svg.hpp>
#include <string>

using namespace matmesh;
using namespace matmesh::io;

namespace {

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("offsets svg: an L shape at h = 1, its reflex corner rounded by an arc of radius 1") {
  Loop l;
  const std::vector<Vec2> p{{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  for (size_t i = 0; i < p.size(); ++i) l.elements.push_back(Line{p[i], p[(i + 1) % p.size()]});
  pipeline::Region d;
  d.shape = normalize({l, {}});
  d.axis = computeMedialAxis(d.shape);
  REQUIRE(d.axis.error.empty());
  const std::string svg = offsetsToSvg({d}, 1.0, "L");
  CHECK(svg.find("<title>offset contours at h = 1 of L</title>") != std::string::npos);
  CHECK(count(svg, "<path ") == 2);  // the boundary and one contour
  CHECK(count(svg, " A1,1 0 0 ") == 1);  // the arc about the reflex corner, less than a half turn
  CHECK(svg.find("M1,-1 ") != std::string::npos);  // the contour starts at (1, 1), y mirrored
  // Beyond the largest radius only the boundary is left.
  CHECK(count(offsetsToSvg({d}, 100.0, "L"), "<path ") == 1);
}
