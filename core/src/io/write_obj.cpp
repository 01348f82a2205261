// Wavefront .obj of the meshes of one input, for viewers and modellers (mesh_io.hpp): a comment naming
// the source, the nodes as `v x y 0`, then a group `g region K` per region with its cells as faces, node
// numbers from 1. A coarse mesh's cells are polygons through their corners and mid-side nodes in turn
// (six or eight vertices), so that curved sides are drawn bent; .obj has no boundary edges or tags.
#include "mesh_file.hpp"

namespace matmesh::io {

std::string objText(const MeshFile& f, const std::string& source) {
  std::string out;
  out.reserve(f.textSize());
  out += "# matmesh mesh of " + oneLine(source) + "\n# ";
  appendInt(out, static_cast<long long>(f.nodes.size()));
  out += " nodes, ";
  appendInt(out, static_cast<long long>(f.cells.size()));
  out += f.coarse ? " cells (polygons through the mid-side nodes), " : " triangles, ";
  appendInt(out, f.regions);
  out += f.regions == 1 ? " region\n" : " regions\n";
  for (Vec2 p : f.nodes) {
    out += "v ";
    appendNumber(out, p.x);
    out += ' ';
    appendNumber(out, p.y);
    out += " 0\n";
  }
  // Every region gets its group, even one without cells, so that a reader counting groups (meshio's
  // obj:group_ids) counts regions.
  size_t c = 0;
  for (int region = 1; region <= f.regions; ++region) {
    out += "g region ";
    appendInt(out, region);
    out += '\n';
    for (; c < f.cells.size() && f.cells[c].region == region; ++c) {
      const MeshFileCell& cell = f.cells[c];
      out += 'f';
      const int corners = cell.type == CellType::Quad8 ? 4 : 3;
      for (int k = 0; k < corners; ++k) {
        out += ' ';
        appendInt(out, cell.nodes[k] + 1);
        if (cell.type != CellType::Triangle) {
          out += ' ';
          appendInt(out, cell.nodes[corners + k] + 1);
        }
      }
      out += '\n';
    }
  }
  return out;
}

}  // namespace matmesh::io
