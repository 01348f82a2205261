// CGAL's Segment Delaunay graph (the dual of the segment Voronoi diagram) as a benchmark peer
// (peers.hpp). CGAL is GPL: this file is compiled into the benchmark only, never into the product.
#include <CGAL/Segment_Delaunay_graph_2.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>
#include <CGAL/Segment_Delaunay_graph_traits_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/version.h>

#include <utility>

#include "peers.hpp"

namespace matmesh::bench {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using FilteredTraits = CGAL::Segment_Delaunay_graph_filtered_traits_without_intersections_2<Kernel>;
using InexactTraits = CGAL::Segment_Delaunay_graph_traits_2<Kernel, CGAL::Field_with_sqrt_tag>;

template <class Traits>
std::string run(const std::vector<IntLoop>& loops, Probe& probe) {
  using Sdg = CGAL::Segment_Delaunay_graph_2<Traits>;
  std::vector<typename Traits::Point_2> points;
  std::vector<std::pair<size_t, size_t>> segments;
  for (const auto& l : loops) {
    const size_t first = points.size();
    for (size_t i = 0; i < l.size(); ++i) {
      points.emplace_back(l[i].x, l[i].y);
      segments.emplace_back(first + i, first + (i + 1) % l.size());
    }
  }
  Sdg sdg;
  probe.start();
  sdg.insert_segments(points, segments.begin(), segments.end());
  probe.stop();
  probe.info = "vertices " + std::to_string(sdg.number_of_vertices()) + ", faces " +
               std::to_string(sdg.number_of_faces());
  // Every end point and every segment is a site: fewer vertices means the insertion went wrong.
  if (sdg.number_of_vertices() < points.size() + segments.size()) {
    return "only " + std::to_string(sdg.number_of_vertices()) + " sites of " +
           std::to_string(points.size() + segments.size());
  }
  return "";
}

}  // namespace

const char* cgalTraitsName(CgalTraits t) {
  return t == CgalTraits::Filtered ? "filtered exact (Segment_Delaunay_graph_filtered_traits_without_"
                                     "intersections_2<Simple_cartesian<double>>)"
                                   : "inexact (Segment_Delaunay_graph_traits_2<Simple_cartesian<double>, "
                                     "Field_with_sqrt_tag>)";
}

std::string runCgalSdg(const std::vector<IntLoop>& loops, CgalTraits traits, Probe& probe) {
  return traits == CgalTraits::Filtered ? run<FilteredTraits>(loops, probe)
                                        : run<InexactTraits>(loops, probe);
}

const char* cgalVersion() { return CGAL_VERSION_STR; }

}  // namespace matmesh::bench
