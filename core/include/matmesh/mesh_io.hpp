// Writers of meshes (mesh.hpp) for finite element programs and for reading by eye, chosen by the output
// file's extension (README, "matmesh mesh"): Gmsh's .msh (4.1 ASCII, or 2.2 for MFEM and older
// readers), VTK's .vtu, Wavefront .obj, Triangle's .node + .ele, .svg, and the project's .json.
//
// A file holds the meshes of every region of one input (regions in file order, numbered from 1); node
// and element numbers are global over them. Tags: in .msh a physical surface per region ("region K") and
// a physical curve per boundary loop ("outer", "hole J"; "region K outer", "region K hole J" when the
// file has several regions), an elementary surface per subdomain and an elementary curve per boundary
// element; in .vtu the cell data `region`, `subdomain`, `element` (MAT element) and `quality` (radius
// ratio); in .node/.ele boundary markers (loop + 1) and the region as the triangle attribute.
#pragma once

#include <matmesh/mesh.hpp>

#include <string>
#include <vector>

namespace matmesh::io {

struct MeshWriteOptions {
  std::string msh_version = "4.1";  // "4.1" or "2.2"
  std::string source;               // the input file, named in headers and comments
};

/// The extensions writeMesh knows (".msh", ".vtu", ".obj", ".node", ".svg", ".json").
bool isMeshExtension(const std::string& path);

/// Writes the fine meshes of the regions of one input to `path` (its extension picks the format; .node
/// also writes the .ele beside it), every file whole or not at all (io::writeFile). Throws io::Error.
void writeMesh(const std::string& path, const std::vector<Mesh>& meshes, const MeshWriteOptions& options);

/// The same for the coarse meshes (second-order triangles and quadrilaterals; .obj and .svg draw their
/// cells as polygons through the mid-side nodes).
void writeCoarseMesh(const std::string& path, const std::vector<CoarseMesh>& meshes,
                     const MeshWriteOptions& options);

}  // namespace matmesh::io
