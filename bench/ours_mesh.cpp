// matmesh-bench-ours-mesh IN.poly [--max-size H] [-o OUT.msh]: our mesher in-process for the mesh
// benchmark (bench/README.md, "The mesh benchmark"), the chain `matmesh mesh` runs — io::load (read,
// tidy, validate, normalise), approximateCurves, computeMedialAxis, decompose, meshDecomposition with
// MeshParams::max_size = H, io::writeMesh — with each stage timed, and the same JSON line of figures
// as the peers (mesh_peer.hpp). The benchmark runs the command line when it has `matmesh mesh`; this
// program measures the library where it does not, and says where the time goes either way.
#include <CLI/CLI.hpp>
#include <iostream>
#include <matmesh/approximate.hpp>
#include <matmesh/io.hpp>
#include <matmesh/mesh.hpp>
#include <matmesh/mesh_io.hpp>
#include <matmesh/validate.hpp>

#include "mesh_peer.hpp"

using namespace matmesh;
using namespace matmesh::bench;

int main(int argc, char** argv) {
  std::string input, output;
  double max_size = 0;
  CLI::App app("our medial-axis mesher in-process, stage by stage, on a .poly file");
  app.add_option("INPUT", input, "Triangle .poly file")->required();
  app.add_option("--max-size", max_size, "upper bound on edge length (0: no size input)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("-o,--output", output,
                 "mesh file to write (.msh, …), as `matmesh mesh -o`; none: not written");
  CLI11_PARSE(app, argc, argv);
  try {
    using Clock = std::chrono::steady_clock;
    nlohmann::ordered_json seconds;
    auto t0 = Clock::now();
    const io::Loaded loaded = io::load(input);
    seconds["read"] = since(t0);
    const auto t_meshing = Clock::now();

    std::vector<Shape> shapes;
    t0 = Clock::now();
    for (size_t k = 0; k < loaded.regions.size(); ++k) {
      std::vector<Issue> issues;
      shapes.push_back(approximateCurves(loaded.regions[k], kDefaultCurveTolerance, &issues));
      if (const std::string why = firstError(issues); !why.empty()) {
        throw std::runtime_error("region " + std::to_string(k + 1) + " approximated by arcs: " + why);
      }
    }
    seconds["prepare"] = since(t0);

    std::vector<MedialAxis> axes;
    t0 = Clock::now();
    for (size_t k = 0; k < shapes.size(); ++k) {
      axes.push_back(computeMedialAxis(shapes[k]));
      if (!axes.back().error.empty())
        throw std::runtime_error("medial axis of region " + std::to_string(k + 1) + ": " + axes.back().error);
    }
    seconds["mat"] = since(t0);

    std::vector<Decomposition> decompositions;
    t0 = Clock::now();
    for (size_t k = 0; k < axes.size(); ++k) {
      decompositions.push_back(decompose(axes[k]));
      if (!decompositions.back().error.empty())
        throw std::runtime_error("decomposition of region " + std::to_string(k + 1) + ": " +
                                 decompositions.back().error);
    }
    seconds["decompose"] = since(t0);

    MeshParams params;
    params.max_size = max_size;
    std::vector<Mesh> meshes;
    t0 = Clock::now();
    for (size_t k = 0; k < axes.size(); ++k) {
      meshes.push_back(meshDecomposition(axes[k], decompositions[k], params));
      if (!meshes.back().error.empty())
        throw std::runtime_error("mesh of region " + std::to_string(k + 1) + ": " + meshes.back().error);
    }
    seconds["mesh"] = since(t0);
    // From the shape read to the triangles: what the peers' "seconds" time (their reading is apart too).
    seconds["meshing"] = since(t_meshing);

    t0 = Clock::now();
    if (!output.empty()) io::writeMesh(output, meshes, io::MeshWriteOptions{"4.1", input});
    seconds["write"] = since(t0);

    // All regions as one node and triangle list for the figures.
    std::vector<Vec2> nodes;
    std::vector<std::array<int, 3>> triangles;
    for (const Mesh& m : meshes) {
      const int base = static_cast<int>(nodes.size());
      nodes.insert(nodes.end(), m.nodes.begin(), m.nodes.end());
      for (const auto& t : m.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    auto figures = meshFigures("ours-inprocess", input, std::move(nodes), std::move(triangles), seconds);
    // "seconds" for the peers is their meshing call; ours is a chain of stages.
    figures["seconds"] = seconds["meshing"];
    figures["max_size"] = max_size;
    size_t subdomains = 0;
    for (const auto& d : decompositions) subdomains += d.subdomains.size();
    figures["subdomains"] = subdomains;
    std::cout << figures.dump() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "error: " << input << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
