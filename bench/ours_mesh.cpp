// matmesh-bench-ours-mesh IN.poly [--max-size H] [-o OUT.msh]: our mesher in-process for the mesh
// benchmark (bench/README.md, "The mesh benchmark"), for when the command line cannot be run: what
// `matmesh mesh IN -o OUT.msh --max-size H` does — pipeline::run (read, prepare, medial axis,
// decomposition, fine mesh, each stage timed by the pipeline) and io::writeMesh — with the same JSON line
// of figures as the peers (mesh_peer.hpp), its stage seconds named as in `matmesh mesh --stats`.
#include <matmesh/mesh_io.hpp>
#include <matmesh/pipeline.hpp>

#include <CLI/CLI.hpp>
#include <iostream>

#include "mesh_peer.hpp"

using namespace matmesh;
using namespace matmesh::bench;

int main(int argc, char** argv) {
  std::string input, output;
  pipeline::Params params;
  CLI::App app("our medial-axis mesher in-process (pipeline::run) on a .poly file");
  app.add_option("INPUT", input, "Triangle .poly file")->required();
  app.add_option("--max-size", params.mesh.max_size, "upper bound on edge length (0: no size input)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("-o,--output", output, "mesh file to write (.msh, …) as `matmesh mesh -o`; none: not written");
  CLI11_PARSE(app, argc, argv);
  try {
    pipeline::Result r = pipeline::run({input}, params);
    if (!r.ok()) throw std::runtime_error(r.error->message);
    std::vector<Mesh> meshes;
    size_t subdomains = 0;
    for (pipeline::Region& region : r.regions) {
      subdomains += region.decomposition.subdomains.size();
      meshes.push_back(std::move(region.mesh));
    }
    const auto t_write = std::chrono::steady_clock::now();
    if (!output.empty()) io::writeMesh(output, meshes, io::MeshWriteOptions{"4.1", input});
    const double write_s = since(t_write);

    std::vector<Vec2> nodes;  // every region's mesh in one list for the figures
    std::vector<std::array<int, 3>> triangles;
    for (const Mesh& m : meshes) {
      const int base = static_cast<int>(nodes.size());
      nodes.insert(nodes.end(), m.nodes.begin(), m.nodes.end());
      for (const auto& t : m.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    const pipeline::StageSeconds& s = r.seconds;
    auto figures = meshFigures("ours-inprocess", input, std::move(nodes), std::move(triangles),
                               {{"read", s.read},
                                {"prepare", s.prepare},
                                {"mat", s.mat},
                                {"decompose", s.decompose},
                                {"mesh", s.mesh},
                                {"write", write_s}});
    // The peers' "seconds" is their meshing call; ours is the chain from the read file to the triangles.
    figures["seconds"] = s.prepare + s.mat + s.decompose + s.mesh;
    figures["max_size"] = params.mesh.max_size;
    figures["subdomains"] = subdomains;
    std::cout << figures.dump() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
