// Shewchuk's Triangle's .node and .ele of the meshes of one input (mesh_io.hpp), numbered from 1 as
// Triangle numbers by default, with a comment naming the source (Triangle skips lines from '#').
//
// .node: "N 2 0 1", then "i x y marker": the boundary marker is loop + 1 for a node on a boundary edge
// (1 the outer loop, 1 + k hole k, of the node's own region) and 0 inside. .ele: "T 3 1" (or "T 6 1"),
// then "i a b c [...] region": the region (from 1) is the triangle's one attribute. Six-node triangles
// are in Triangle's -o2 order: the corners counter-clockwise, then the mid-side nodes of the sides
// opposite the first, second and third corner (Gmsh's order has the side from corner i to i + 1 at
// 3 + i, so Triangle's nodes are Gmsh's 0 1 2 4 5 3). Triangle has no quadrilaterals.
#include "mesh_file.hpp"

#include <matmesh/io.hpp>

namespace matmesh::io {

TriangleFiles trianglePair(const std::string& path, const MeshFile& f, const std::string& source) {
  for (const MeshFileCell& c : f.cells) {
    if (c.type == CellType::Quad8)
      throw Error(path + ": Triangle's format has no quadrilaterals (region " + std::to_string(c.region) +
                  " has one): write the coarse mesh as .msh, .vtu, .obj, .svg or .json");
  }
  std::vector<int> marker(f.nodes.size(), 0);
  for (const MeshFileEdge& e : f.boundary) {
    for (int k = 0; k < f.edgeNodeCount(); ++k) marker[e.nodes[k]] = e.loop + 1;
  }
  const std::string comment = "# matmesh mesh of " + oneLine(source) + "\n";

  TriangleFiles out;
  out.node.reserve(f.textSize());
  out.node += comment;
  appendInt(out.node, static_cast<long long>(f.nodes.size()));
  out.node += " 2 0 1\n";
  for (size_t i = 0; i < f.nodes.size(); ++i) {
    appendInt(out.node, static_cast<long long>(i) + 1);
    out.node += ' ';
    appendNumber(out.node, f.nodes[i].x);
    out.node += ' ';
    appendNumber(out.node, f.nodes[i].y);
    out.node += ' ';
    appendInt(out.node, marker[i]);
    out.node += '\n';
  }

  static constexpr int kTriangleOrder[6] = {0, 1, 2, 4, 5, 3};
  const bool six = f.coarse;  // a coarse mesh without quadrilaterals has six-node triangles only
  const int per_cell = six ? 6 : 3;
  out.ele.reserve(f.textSize());
  out.ele += comment;
  appendInt(out.ele, static_cast<long long>(f.cells.size()));
  out.ele += six ? " 6 1\n" : " 3 1\n";
  for (size_t t = 0; t < f.cells.size(); ++t) {
    appendInt(out.ele, static_cast<long long>(t) + 1);
    for (int k = 0; k < per_cell; ++k) {
      out.ele += ' ';
      appendInt(out.ele, f.cells[t].nodes[kTriangleOrder[k]] + 1);
    }
    out.ele += ' ';
    appendInt(out.ele, f.cells[t].region);
    out.ele += '\n';
  }
  return out;
}

}  // namespace matmesh::io
