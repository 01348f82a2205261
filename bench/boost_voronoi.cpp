// Boost.Polygon's segment Voronoi diagram as a benchmark peer (peers.hpp).
#include <boost/polygon/voronoi.hpp>
#include <boost/version.hpp>

#include "peers.hpp"

namespace matmesh::bench {
namespace {

struct Segment {
  IPoint a, b;
};

}  // namespace
}  // namespace matmesh::bench

namespace boost::polygon {
template <>
struct geometry_concept<matmesh::bench::IPoint> {
  typedef point_concept type;
};
template <>
struct point_traits<matmesh::bench::IPoint> {
  typedef int32_t coordinate_type;
  static coordinate_type get(const matmesh::bench::IPoint& p, orientation_2d o) {
    return o == HORIZONTAL ? p.x : p.y;
  }
};
template <>
struct geometry_concept<matmesh::bench::Segment> {
  typedef segment_concept type;
};
template <>
struct segment_traits<matmesh::bench::Segment> {
  typedef int32_t coordinate_type;
  typedef matmesh::bench::IPoint point_type;
  static point_type get(const matmesh::bench::Segment& s, direction_1d d) { return d.to_int() ? s.b : s.a; }
};
}  // namespace boost::polygon

namespace matmesh::bench {

std::string runBoostVoronoi(const std::vector<IntLoop>& loops, Probe& probe) {
  std::vector<Segment> segments;
  for (const auto& l : loops) {
    for (size_t i = 0; i < l.size(); ++i) segments.push_back({l[i], l[(i + 1) % l.size()]});
  }
  boost::polygon::voronoi_diagram<double> vd;
  probe.start();
  boost::polygon::construct_voronoi(segments.begin(), segments.end(), &vd);
  probe.stop();
  probe.info = "vertices " + std::to_string(vd.num_vertices()) + ", edges " + std::to_string(vd.num_edges());
  return vd.num_cells() == 0 ? "empty diagram" : "";
}

const char* boostVersion() { return BOOST_LIB_VERSION; }

}  // namespace matmesh::bench
