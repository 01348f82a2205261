// The project's own mesh document (.json) of the meshes of one input (mesh_io.hpp):
//
// {"format": "matmesh-mesh", "version": 1, "file": "INPUT",
//  "nodes": [[x, y], …],
//  "triangles": [[a, b, c], …],
//  "region": [K, …], "subdomain": [s, …], "element": [e, …],
//  "boundary": [{"nodes": [a, b], "loop": L, "element": E, "region": K}, …]}
//
// - `nodes`: every region's nodes, region after region; coordinates with full double precision (they
//   read back to the same doubles). Every other index counts from 0 into this list.
// - `triangles`: counter-clockwise, region after region. A coarse mesh (`--coarse`) has `cells` instead:
//   six-node triangles and eight-node quadrilaterals, corners counter-clockwise then the mid-side nodes,
//   side i between corners i and i + 1 (Gmsh's order).
// - `region`, `subdomain`, `element`: one entry per triangle (or cell): its region (from 1, in the order
//   of the input's regions), its subdomain and the MAT element of the Voronoi region holding it (both the
//   region's own indices, as in the region's decomposition and `matmesh mat`'s loop and element).
// - `boundary`: the boundary edges, domain on the left, on element `element` of loop `loop` (0 the outer
//   loop, k hole k) of region `region`; in a coarse mesh `nodes` is [a, b, mid-side node].
#include "mesh_file.hpp"

#include <nlohmann/json.hpp>

#include <utility>

namespace matmesh::io {
namespace {

template <class F>
void appendList(std::string& out, const char* key, size_t count, const F& entry) {
  out += ",\n \"";
  out += key;
  out += "\": [";
  for (size_t i = 0; i < count; ++i) {
    out += i == 0 ? "\n  " : ",\n  ";
    entry(out, i);
  }
  out += count == 0 ? "]" : "\n ]";
}

}  // namespace

std::string meshJson(const MeshFile& f, const std::string& source) {
  const nlohmann::json file = source;
  std::string out;
  out.reserve(f.textSize());
  out += "{\"format\": \"matmesh-mesh\", \"version\": 1, \"file\": ";
  out += file.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  appendList(out, "nodes", f.nodes.size(), [&](std::string& o, size_t i) {
    o += '[';
    appendNumber(o, f.nodes[i].x);
    o += ", ";
    appendNumber(o, f.nodes[i].y);
    o += ']';
  });
  appendList(out, f.coarse ? "cells" : "triangles", f.cells.size(), [&](std::string& o, size_t i) {
    const MeshFileCell& c = f.cells[i];
    o += '[';
    for (int k = 0; k < nodeCount(c.type); ++k) {
      if (k > 0) o += ", ";
      appendInt(o, c.nodes[k]);
    }
    o += ']';
  });
  // Per-cell lists are short numbers: one line each reads better than one number a line.
  const std::pair<const char*, int MeshFileCell::*> per_cell[] = {{"region", &MeshFileCell::region},
                                                                  {"subdomain", &MeshFileCell::subdomain},
                                                                  {"element", &MeshFileCell::element}};
  for (const auto& [key, field] : per_cell) {
    out += ",\n \"";
    out += key;
    out += "\": [";
    for (size_t i = 0; i < f.cells.size(); ++i) {
      if (i > 0) out += ", ";
      appendInt(out, f.cells[i].*field);
    }
    out += ']';
  }
  appendList(out, "boundary", f.boundary.size(), [&](std::string& o, size_t i) {
    const MeshFileEdge& e = f.boundary[i];
    o += "{\"nodes\": [";
    for (int k = 0; k < f.edgeNodeCount(); ++k) {
      if (k > 0) o += ", ";
      appendInt(o, e.nodes[k]);
    }
    o += "], \"loop\": ";
    appendInt(o, e.loop);
    o += ", \"element\": ";
    appendInt(o, e.element);
    o += ", \"region\": ";
    appendInt(o, e.region);
    o += '}';
  });
  out += "\n}\n";
  return out;
}

}  // namespace matmesh::io
