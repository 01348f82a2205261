// VTK's XML unstructured grid (.vtu, ASCII) of the meshes of one input, for ParaView (mesh_io.hpp).
// Points are the nodes at z = 0; cells the triangles (VTK_TRIANGLE, 5), or the coarse mesh's six-node
// triangles (VTK_QUADRATIC_TRIANGLE, 22) and eight-node quadrilaterals (VTK_QUADRATIC_QUAD, 23), whose
// node order is Gmsh's. Boundary edges are not cells here: a cell array per cell would have to give them
// a subdomain. Cell data: `region` (from 1), `subdomain` and `element` (the region's own indices: the
// subdomain and the MAT element of the Voronoi region holding the cell) and `quality` (the radius ratio
// of the cell's corners; for a quadrilateral the least one of its corner triangles over a square's, as
// mesh_file.hpp defines it).
#include "mesh_file.hpp"

namespace matmesh::io {
namespace {

int vtkType(CellType t) {
  switch (t) {
    case CellType::Triangle:
      return 5;
    case CellType::Triangle6:
      return 22;
    case CellType::Quad8:
      return 23;
  }
  return 0;
}

std::string escapeComment(const std::string& s) {
  // "--" may not occur inside an XML comment.
  std::string out;
  for (char c : oneLine(s)) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

template <class F>
void appendArray(std::string& out, const char* type, const char* name, size_t count, const F& value) {
  out += "        <DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += "\" format=\"ascii\">\n";
  for (size_t i = 0; i < count; ++i) {
    out += i % 12 == 0 ? "          " : " ";
    value(out, i);
    if (i % 12 == 11 || i + 1 == count) out += '\n';
  }
  out += "        </DataArray>\n";
}

}  // namespace

std::string vtuText(const MeshFile& f, const std::string& source) {
  std::string out;
  out.reserve(2 * f.textSize());  // the cell data come on top of the cells
  out += "<?xml version=\"1.0\"?>\n<!-- matmesh mesh of " + escapeComment(source) + " -->\n";
  out +=
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  out += "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"";
  appendInt(out, static_cast<long long>(f.nodes.size()));
  out += "\" NumberOfCells=\"";
  appendInt(out, static_cast<long long>(f.cells.size()));
  out += "\">\n      <Points>\n";
  out += "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Vec2 p : f.nodes) {
    out += "          ";
    appendNumber(out, p.x);
    out += ' ';
    appendNumber(out, p.y);
    out += " 0\n";
  }
  out += "        </DataArray>\n      </Points>\n      <Cells>\n";
  out += "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const MeshFileCell& c : f.cells) {
    out += "         ";
    for (int k = 0; k < nodeCount(c.type); ++k) {
      out += ' ';
      appendInt(out, c.nodes[k]);
    }
    out += '\n';
  }
  out += "        </DataArray>\n";
  std::vector<long long> offsets;
  offsets.reserve(f.cells.size());
  long long end = 0;
  for (const MeshFileCell& c : f.cells) offsets.push_back(end += nodeCount(c.type));
  appendArray(out, "Int64", "offsets", offsets.size(),
              [&](std::string& o, size_t i) { appendInt(o, offsets[i]); });
  appendArray(out, "UInt8", "types", f.cells.size(),
              [&](std::string& o, size_t i) { appendInt(o, vtkType(f.cells[i].type)); });
  out += "      </Cells>\n      <CellData Scalars=\"quality\">\n";
  appendArray(out, "Int32", "region", f.cells.size(),
              [&](std::string& o, size_t i) { appendInt(o, f.cells[i].region); });
  appendArray(out, "Int32", "subdomain", f.cells.size(),
              [&](std::string& o, size_t i) { appendInt(o, f.cells[i].subdomain); });
  appendArray(out, "Int32", "element", f.cells.size(),
              [&](std::string& o, size_t i) { appendInt(o, f.cells[i].element); });
  appendArray(out, "Float64", "quality", f.cells.size(),
              [&](std::string& o, size_t i) { appendNumber(o, f.cells[i].quality); });
  out += "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

}  // namespace matmesh::io
