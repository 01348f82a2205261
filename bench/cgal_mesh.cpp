// matmesh-bench-cgal-mesh IN.poly [--max-size H]: the mesh benchmark's CGAL peer (bench/README.md, "The
// mesh benchmark"), a whole process like `matmesh mesh`. It reads Triangle's .poly, inserts its segments
// as constraints of a Constrained_Delaunay_triangulation_2 (Exact_predicates_inexact_constructions_kernel)
// and refines it with CGAL::refine_Delaunay_mesh_2 under Delaunay_mesh_size_criteria_2(0.125, H): B =
// sin² of the smallest angle = 0.125, i.e. 20.7°, and edges at most H (H = 0: no size bound, the
// quality bound alone). The holes are left out by seeds (the file's hole points, or a point inside
// every hole loop). Prints one JSON line of figures (mesh_peer.hpp). GPL: bench/ only.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <iostream>
#include <utility>

#include "mesh_peer.hpp"

using namespace matmesh;
using namespace matmesh::bench;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
// The vertex's info numbers the nodes of the result without a map from handles.
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K, CGAL::Triangulation_vertex_base_with_info_2<int, K>>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;

}  // namespace

int main(int argc, char** argv) {
  const PeerArgs args = parsePeerArgs(argc, argv, "CGAL refine_Delaunay_mesh_2 (20.7°) of a .poly file");
  try {
    const auto t_read = std::chrono::steady_clock::now();
    const PolyFile poly = readPolyFile(args.input);
    // Seeds from loops only when the file has no hole points (polyLoops walks every segment).
    const std::vector<Vec2> holes = poly.holes.empty() ? holeSeeds(poly, polyLoops(poly)) : poly.holes;
    std::vector<K::Point_2> points;
    points.reserve(poly.points.size());
    for (const Vec2 p : poly.points) points.emplace_back(p.x, p.y);
    std::vector<std::pair<std::size_t, std::size_t>> segments;
    segments.reserve(poly.segments.size());
    for (const auto& s : poly.segments) segments.emplace_back(s[0], s[1]);
    std::vector<K::Point_2> seeds;
    for (const Vec2 h : holes) seeds.emplace_back(h.x, h.y);
    const double read_s = since(t_read);

    // The meshing: the constrained triangulation (points spatially sorted, as CGAL inserts a range) and
    // its refinement.
    const auto t_mesh = std::chrono::steady_clock::now();
    CDT cdt;
    cdt.insert_constraints(points.begin(), points.end(), segments.begin(), segments.end());
    const double cdt_s = since(t_mesh);
    const auto t_refine = std::chrono::steady_clock::now();
    CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(0.125, args.max_size), false);
    const double refine_s = since(t_refine);
    const double mesh_s = since(t_mesh);

    const auto t_out = std::chrono::steady_clock::now();
    std::vector<Vec2> nodes;
    nodes.reserve(cdt.number_of_vertices());
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
      v->info() = static_cast<int>(nodes.size());
      nodes.push_back({v->point().x(), v->point().y()});
    }
    std::vector<std::array<int, 3>> triangles;
    triangles.reserve(cdt.number_of_faces());
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->is_in_domain())
        triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    }
    const double extract_s = since(t_out);
    auto figures = meshFigures(
        "cgal", args.input, std::move(nodes), std::move(triangles),
        {{"read", read_s}, {"cdt", cdt_s}, {"refine", refine_s}, {"extract", extract_s}, {"mesh", mesh_s}});
    figures["max_size"] = args.max_size;
    figures["criteria"] = {{"aspect_bound", 0.125}, {"size_bound", args.max_size}};
    std::cout << figures.dump() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
