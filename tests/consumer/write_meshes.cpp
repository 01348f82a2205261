// Writes every sample mesh of tests/core/mesh_samples.hpp in every format into a directory, each with
// an expectation document taken from the mesh structs themselves (not from the writers), for
// read_mesh.py to compare with what meshio, gmsh and its parser of Triangle's format read back.
//
// Usage: matmesh-write-meshes DIR. Per sample NAME: NAME.msh (4.1), NAME-2.2.msh, NAME.vtu, NAME.obj,
// NAME.node + NAME.ele, NAME.svg, NAME.json and NAME.expect.json:
//   {"name", "coarse", "regions", "source",
//    "nodes": [[x, y], …]                       (every region's, numbered on),
//    "cells": [{"type": "triangle|triangle6|quad8", "nodes": […], "region": K, "subdomain": s, "element":
//    e}], "boundary": [{"nodes": [a, b(, mid)], "region": K, "loop": L, "element": E}], "node_error": "…"
//    (when .node/.ele cannot hold the mesh: its message)}
#include <matmesh/io.hpp>
#include <matmesh/mesh_io.hpp>

#include "../core/mesh_samples.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <iostream>

using namespace matmesh;
using nlohmann::json;

namespace {

// The sample's regions numbered on, as the writers' contract says they are.
json expectation(const test::MeshSample& s, const std::string& source) {
  json nodes = json::array(), cells = json::array(), boundary = json::array();
  int first = 0;
  auto shifted = [&](const auto& ids) {
    json out = json::array();
    for (int i : ids) out.push_back(i + first);
    return out;
  };
  for (size_t k = 0; k < s.fine.size(); ++k) {
    const Mesh& m = s.fine[k];
    for (Vec2 p : m.nodes) nodes.push_back({p.x, p.y});
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      cells.push_back({{"type", "triangle"},
                       {"nodes", shifted(m.triangles[t])},
                       {"region", k + 1},
                       {"subdomain", m.triangle_subdomain[t]},
                       {"element", m.triangle_element[t]}});
    }
    for (const auto& e : m.boundary) {
      boundary.push_back({{"nodes", shifted(std::array<int, 2>{e.a, e.b})},
                          {"region", k + 1},
                          {"loop", e.loop},
                          {"element", e.element}});
    }
    first += static_cast<int>(m.nodes.size());
  }
  for (size_t k = 0; k < s.coarse.size(); ++k) {
    const CoarseMesh& m = s.coarse[k];
    for (Vec2 p : m.nodes) nodes.push_back({p.x, p.y});
    for (size_t c = 0; c < m.cells.size(); ++c) {
      cells.push_back({{"type", m.cells[c].size() == 8 ? "quad8" : "triangle6"},
                       {"nodes", shifted(m.cells[c])},
                       {"region", k + 1},
                       {"subdomain", m.cell_subdomain[c]},
                       {"element", m.cell_element[c]}});
    }
    for (size_t e = 0; e < m.boundary.size(); ++e) {
      boundary.push_back({{"nodes", shifted(m.boundary[e])},
                          {"region", k + 1},
                          {"loop", m.boundary_tags[e].loop},
                          {"element", m.boundary_tags[e].element}});
    }
    first += static_cast<int>(m.nodes.size());
  }
  const bool coarse = !s.coarse.empty();
  return {{"name", s.name},
          {"coarse", coarse},
          {"regions", coarse ? s.coarse.size() : s.fine.size()},
          {"source", source},
          {"nodes", std::move(nodes)},
          {"cells", std::move(cells)},
          {"boundary", std::move(boundary)}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: matmesh-write-meshes DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  try {
    for (const auto& s : test::meshSamples()) {
      io::MeshWriteOptions options;
      options.source = "samples/" + s.name + ".json";
      json expect = expectation(s, options.source);
      auto write = [&](const std::string& file, const std::string& version) {
        options.msh_version = version;
        const std::string path = (dir / file).string();
        if (s.coarse.empty()) {
          io::writeMesh(path, s.fine, options);
        } else {
          io::writeCoarseMesh(path, s.coarse, options);
        }
      };
      for (const char* ext : {".msh", ".vtu", ".obj", ".svg", ".json"}) write(s.name + ext, "4.1");
      write(s.name + "-2.2.msh", "2.2");
      try {
        write(s.name + ".node", "4.1");
      } catch (const io::Error& e) {
        expect["node_error"] = e.what();
      }
      std::ofstream((dir / (s.name + ".expect.json")).string()) << expect.dump(1) << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
