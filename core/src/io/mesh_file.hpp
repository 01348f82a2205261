// What one mesh file holds, whatever its format (mesh_io.hpp): the fine or coarse meshes of the regions
// of one input flattened into one node and cell numbering, checked once, with each cell's quality, so
// that every format's writer only formats. Internal to core/src/io.
#pragma once

#include <matmesh/mesh.hpp>
#include <matmesh/mesh_io.hpp>

#include <array>
#include <string>
#include <vector>

namespace matmesh::io {

/// Gmsh's names for the cells of a mesh file: the fine mesh's triangles, the coarse mesh's second-order
/// triangles and quadrilaterals.
enum class CellType : unsigned char { Triangle, Triangle6, Quad8 };

/// Number of nodes of a cell of this type (3, 6, 8).
int nodeCount(CellType type);

/// A cell: nodes in Gmsh's order (corners counter-clockwise, then the mid-side nodes, side i between
/// corners i and i+1), indices into MeshFile::nodes.
struct MeshFileCell {
  CellType type = CellType::Triangle;
  std::array<int, 8> nodes{};  // the first nodeCount(type) are used
  int region = 1;              // from 1, in the order of the input's regions
  int subdomain = 0;           // the region's own index (Decomposition::subdomains)
  int element = 0;             // the region's own MAT element of the Voronoi region holding it
  /// Radius ratio 2·r_in/r_circ (mesh.hpp) of the cell's corners; for a quadrilateral, the least radius
  /// ratio of its four corner triangles (a corner and its two neighbours) over a square's, 2(√2 − 1), so
  /// that a square is 1 and a quadrilateral with a corner turned inside out 0.
  double quality = 0.0;
};

/// A boundary edge, the domain on its left: corners a, b and, in a coarse mesh, the mid-side node.
struct MeshFileEdge {
  std::array<int, 3> nodes{};
  int region = 1;
  int loop = 0;     // 0 the outer loop, k hole k
  int element = 0;  // index in the loop
};

/// The meshes of all regions: region k's nodes are [region_first_node[k - 1], region_first_node[k]),
/// its cells and edges follow the earlier regions' in their mesh's order.
struct MeshFile {
  bool coarse = false;  // second-order cells and three-node boundary edges
  int regions = 0;
  std::vector<Vec2> nodes;
  std::vector<int> region_first_node;  // regions + 1 entries
  std::vector<MeshFileCell> cells;
  std::vector<MeshFileEdge> boundary;

  int edgeNodeCount() const { return coarse ? 3 : 2; }
  /// An upper estimate of a format's length, to reserve it once: a big mesh's text is hundreds of
  /// megabytes, and growing it by doubling copies it over and over.
  size_t textSize() const;
};

/// The meshes of one input as one file; throws Error("PATH: region K: …") for a mesh with an error, a
/// node index out of range, per-cell lists of the wrong length, a coordinate that is not finite, a
/// negative loop or subdomain, or nodes without cells.
MeshFile meshFile(const std::string& path, const std::vector<Mesh>& meshes);
MeshFile meshFile(const std::string& path, const std::vector<CoarseMesh>& meshes);

/// The formats. Coordinates and qualities have full double precision (appendNumber); `source` is the
/// input file, named in the headers. trianglePair throws Error("PATH: …") for quadrilaterals, which
/// Triangle's .ele cannot hold.
std::string mshText(const MeshFile& file, const std::string& version);
std::string vtuText(const MeshFile& file, const std::string& source);
std::string objText(const MeshFile& file, const std::string& source);
struct TriangleFiles {
  std::string node, ele;
};
TriangleFiles trianglePair(const std::string& path, const MeshFile& file, const std::string& source);
std::string meshSvg(const MeshFile& file, const std::string& title);
std::string meshJson(const MeshFile& file, const std::string& source);

/// Appends the shortest text that reads back as exactly `v` (std::to_chars; -0 as 0).
void appendNumber(std::string& out, double v);
/// Appends an integer in decimal.
void appendInt(std::string& out, long long v);

/// `text` with control characters (line breaks) replaced by spaces, for one-line comments.
std::string oneLine(const std::string& text);

}  // namespace matmesh::io
