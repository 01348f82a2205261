// matmesh-bench-gmsh-mesh IN.poly [--max-size H]: the mesh benchmark's Gmsh peer (bench/README.md, "The
// mesh benchmark"), a whole process like `matmesh mesh`. It builds the .poly's loops in Gmsh's built-in
// CAD kernel (gmsh::model::geo: a point per vertex, a line per segment, a curve loop per loop, one plane
// surface whose first loop is the outer one and the others its holes), meshes it in 2D with the
// Frontal-Delaunay algorithm (Mesh.Algorithm 6) on one thread, and reads the triangles back. Without
// --max-size the points carry no size, so Gmsh's sizes come from the boundary alone (no size input);
// with it, Mesh.MeshSizeMax = H. Mesh.MeshSizeFromCurvature is off (the input is straight lines).
// Prints one JSON line of figures (mesh_peer.hpp). GPL: bench/ only.
#include <gmsh.h>

#include <cmath>
#include <iostream>

#include "mesh_peer.hpp"

using namespace matmesh;
using namespace matmesh::bench;

namespace {

double absArea(const PolyFile& poly, const std::vector<int>& loop) {
  double a = 0;
  for (size_t i = 0; i < loop.size(); ++i)
    a += cross(poly.points[loop[i]], poly.points[loop[(i + 1) % loop.size()]]);
  return std::abs(0.5 * a);
}

}  // namespace

int main(int argc, char** argv) {
  const PeerArgs args = parsePeerArgs(argc, argv, "Gmsh Frontal-Delaunay (one thread) of a .poly file");
  try {
    const auto t_read = std::chrono::steady_clock::now();
    const PolyFile poly = readPolyFile(args.input);
    std::vector<std::vector<int>> loops = polyLoops(poly);
    // The outer loop first: the plane surface takes its first curve loop as the boundary.
    size_t outer = 0;
    for (size_t k = 1; k < loops.size(); ++k) {
      if (absArea(poly, loops[k]) > absArea(poly, loops[outer])) outer = k;
    }
    std::swap(loops[0], loops[outer]);
    const double read_s = since(t_read);

    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.Algorithm", 6);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    if (args.max_size > 0) gmsh::option::setNumber("Mesh.MeshSizeMax", args.max_size);

    const auto t_geo = std::chrono::steady_clock::now();
    gmsh::model::add("poly");
    for (size_t i = 0; i < poly.points.size(); ++i) {
      gmsh::model::geo::addPoint(poly.points[i].x, poly.points[i].y, 0.0, 0.0, static_cast<int>(i + 1));
    }
    std::vector<int> wires;
    int line = 0;
    for (const auto& loop : loops) {
      std::vector<int> curves;
      curves.reserve(loop.size());
      for (size_t i = 0; i < loop.size(); ++i) {
        curves.push_back(gmsh::model::geo::addLine(loop[i] + 1, loop[(i + 1) % loop.size()] + 1, ++line));
      }
      wires.push_back(gmsh::model::geo::addCurveLoop(curves));
    }
    gmsh::model::geo::addPlaneSurface(wires);
    gmsh::model::geo::synchronize();
    const double geo_s = since(t_geo);

    const auto t_mesh = std::chrono::steady_clock::now();
    gmsh::model::mesh::generate(2);
    const double mesh_s = since(t_mesh);

    const auto t_out = std::chrono::steady_clock::now();
    std::vector<std::size_t> node_tags, element_tags, element_nodes;
    std::vector<double> coord, parametric;
    gmsh::model::mesh::getNodes(node_tags, coord, parametric, -1, -1, false, false);
    gmsh::model::mesh::getElementsByType(2, element_tags, element_nodes);  // 2: the three-node triangle
    std::size_t max_tag = 0;
    for (std::size_t t : node_tags) max_tag = std::max(max_tag, t);
    std::vector<int> index(max_tag + 1, -1);
    std::vector<Vec2> nodes(node_tags.size());
    for (size_t i = 0; i < node_tags.size(); ++i) {
      index[node_tags[i]] = static_cast<int>(i);
      nodes[i] = {coord[3 * i], coord[3 * i + 1]};
    }
    std::vector<std::array<int, 3>> triangles(element_tags.size());
    for (size_t t = 0; t < triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) triangles[t][k] = index.at(element_nodes[3 * t + k]);
    }
    const double extract_s = since(t_out);
    gmsh::finalize();
    auto figures =
        meshFigures("gmsh", args.input, std::move(nodes), std::move(triangles),
                    {{"read", read_s}, {"geometry", geo_s}, {"mesh", mesh_s}, {"extract", extract_s}});
    figures["max_size"] = args.max_size;
    figures["gmsh_version"] = GMSH_API_VERSION;
    std::cout << figures.dump() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (...) {  // the Gmsh API of some versions throws other types
    std::cerr << "error: " << args.input << ": Gmsh failed\n";
    return 1;
  }
  return 0;
}
