// Writers of meshes (mesh.hpp) for finite element programs and for reading by eye, chosen by the output
// file's extension (README, "matmesh mesh"): Gmsh's .msh (4.1 ASCII, or 2.2 for MFEM and older
// readers), VTK's .vtu, Wavefront .obj, Triangle's .node + .ele, .svg, and the project's .json (its
// schema atop core/src/io/write_mesh_json.cpp).
//
// A file holds the meshes of every region of one input (regions in file order, numbered from 1); node
// and element numbers are global over them, region after region, each region's nodes and cells in its
// mesh's order (node i is number i + 1 where a format counts from 1). Tags: in .msh a physical surface
// per region (tag K, "region K") and a physical curve per boundary loop ("outer", "hole J"; "region K
// outer", "region K hole J" when the file has several regions; tags 1, 2, … by region and loop), an
// elementary surface per subdomain and an elementary curve per boundary element (tags 1, 2, … by region,
// subdomain or loop and element), no point entities (core/src/io/write_msh.cpp says how nodes and
// elements are laid out); in .vtu the cell data `region`, `subdomain`, `element` (MAT element) and
// `quality` (radius ratio; for a coarse quadrilateral the least radius ratio of its corner triangles over
// a square's); in .node/.ele boundary markers (loop + 1, 0 inside) and the region as the triangle
// attribute. `subdomain` and `element` are each region's own indices everywhere.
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
/// also writes the .ele beside it, the same name with .ele), every file whole or not at all (through a
/// temporary PATH.part, as io::writeFile; a .node and its .ele both or neither), byte-identical for the
/// same meshes and options; coordinates with full double precision. Throws io::Error("PATH: …") for an
/// unknown extension or .msh version, a mesh with an error, indices out of range, coordinates that are
/// not finite or nodes without cells ("PATH: region K: …"), and when the file cannot be written.
void writeMesh(const std::string& path, const std::vector<Mesh>& meshes, const MeshWriteOptions& options);

/// The same for the coarse meshes (second-order triangles and quadrilaterals; .obj and .svg draw their
/// cells as polygons through the mid-side nodes; .ele holds six-node triangles in Triangle's order, and
/// a mesh with a quadrilateral cannot be written as .node: io::Error).
void writeCoarseMesh(const std::string& path, const std::vector<CoarseMesh>& meshes,
                     const MeshWriteOptions& options);

}  // namespace matmesh::io
