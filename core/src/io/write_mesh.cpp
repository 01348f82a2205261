// The mesh writers' entry points (mesh_io.hpp): the output's extension picks the format, the meshes are
// flattened and checked (mesh_file.cpp) and every text formatted before any file is touched, and the
// files of one output (Triangle's .node and .ele) are all replaced or none.
#include "mesh_file.hpp"

#include <matmesh/io.hpp>
#include <matmesh/mesh_io.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <utility>

namespace matmesh::io {
namespace {

constexpr std::array<const char*, 6> kExtensions{".msh", ".vtu", ".obj", ".node", ".svg", ".json"};

std::string extensionOf(const std::string& path) { return std::filesystem::path(path).extension().string(); }

using Outputs = std::vector<std::pair<std::string, std::string>>;  // path, text

// io::writeFile for several files at once: every text goes to PATH.part first, and only when all are
// written are they renamed into place; if a rename fails, the files already renamed are removed too,
// so that a .node never sits beside an .ele of another mesh.
void writeFiles(const Outputs& outputs) {
  auto removeAll = [&](size_t begin, size_t end, bool temp) {
    std::error_code ignored;
    for (size_t i = begin; i < end; ++i)
      std::filesystem::remove(outputs[i].first + (temp ? ".part" : ""), ignored);
  };
  for (size_t i = 0; i < outputs.size(); ++i) {
    std::ofstream out(outputs[i].first + ".part", std::ios::binary | std::ios::trunc);
    if (out) out.write(outputs[i].second.data(), static_cast<std::streamsize>(outputs[i].second.size()));
    if (!out || !out.flush()) {
      out.close();
      removeAll(0, i + 1, true);
      throw Error(outputs[i].first + ": cannot write the file");
    }
  }
  for (size_t i = 0; i < outputs.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(outputs[i].first + ".part", outputs[i].first, ec);
    if (ec) {
      removeAll(0, i, false);
      removeAll(i, outputs.size(), true);
      throw Error(outputs[i].first + ": cannot write the file: " + ec.message());
    }
  }
}

void requireMeshExtension(const std::string& path) {
  if (isMeshExtension(path)) return;
  std::string known;
  for (const char* e : kExtensions) known += std::string(known.empty() ? "" : ", ") + e;
  const std::string ext = extensionOf(path);
  throw Error(path + ": unknown mesh format " + (ext.empty() ? "(no extension)" : "\"" + ext + "\"") +
              ": the extension must be one of " + known);
}

Outputs format(const std::string& path, const MeshFile& file, const MeshWriteOptions& options) {
  const std::string ext = extensionOf(path);
  if (ext == ".msh") {
    if (options.msh_version != "4.1" && options.msh_version != "2.2")
      throw Error(path + ": unknown .msh version \"" + options.msh_version + "\" (4.1 or 2.2)");
    return {{path, mshText(file, options.msh_version)}};
  }
  if (ext == ".vtu") return {{path, vtuText(file, options.source)}};
  if (ext == ".obj") return {{path, objText(file, options.source)}};
  if (ext == ".svg") return {{path, meshSvg(file, options.source)}};
  if (ext == ".json") return {{path, meshJson(file, options.source)}};
  TriangleFiles t = trianglePair(path, file, options.source);
  const std::string ele = std::filesystem::path(path).replace_extension(".ele").string();
  return {{path, std::move(t.node)}, {ele, std::move(t.ele)}};
}

}  // namespace

bool isMeshExtension(const std::string& path) {
  const std::string ext = extensionOf(path);
  for (const char* e : kExtensions) {
    if (ext == e) return true;
  }
  return false;
}

void writeMesh(const std::string& path, const std::vector<Mesh>& meshes, const MeshWriteOptions& options) {
  requireMeshExtension(path);
  writeFiles(format(path, meshFile(path, meshes), options));
}

void writeCoarseMesh(const std::string& path, const std::vector<CoarseMesh>& meshes,
                     const MeshWriteOptions& options) {
  requireMeshExtension(path);
  writeFiles(format(path, meshFile(path, meshes), options));
}

}  // namespace matmesh::io
