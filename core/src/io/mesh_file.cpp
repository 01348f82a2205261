// The meshes of the regions of one input flattened into one numbering for the writers (mesh_file.hpp):
// region by region, nodes, cells and boundary edges in their mesh's order, every index checked before a
// writer touches it, every cell's quality computed once so that the formats that carry it agree.
#include "mesh_file.hpp"

#include <matmesh/io.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace matmesh::io {
namespace {

// A square's corner triangle is right-angled and isosceles: 2·r_in/r_circ = 2(√2 − 1).
const double kSquareCornerRatio = 2.0 * (std::sqrt(2.0) - 1.0);

double cellQuality(const MeshFile& f, const MeshFileCell& c) {
  const auto at = [&](int i) { return f.nodes[c.nodes[i]]; };
  if (c.type != CellType::Quad8) return radiusRatio(at(0), at(1), at(2));
  double least = 1.0;
  for (int i = 0; i < 4; ++i) {
    const Vec2 prev = at((i + 3) % 4), corner = at(i), next = at((i + 1) % 4);
    if (cross(next - corner, prev - corner) <= 0.0) return 0.0;
    least = std::min(least, radiusRatio(prev, corner, next));
  }
  return std::min(1.0, least / kSquareCornerRatio);
}

// Checks and copies the regions' meshes one after the other, numbering their nodes on.
class Flattener {
 public:
  Flattener(const std::string& path, bool coarse) : path_(path) { file_.coarse = coarse; }

  void reserve(size_t nodes, size_t cells, size_t edges) {
    file_.nodes.reserve(nodes);
    file_.cells.reserve(cells);
    file_.boundary.reserve(edges);
  }

  void beginRegion(const std::string& error, const std::vector<Vec2>& nodes) {
    region_ = ++file_.regions;
    first_ = static_cast<int>(file_.nodes.size());
    count_ = static_cast<int>(nodes.size());
    first_cell_ = file_.cells.size();
    if (!error.empty()) fail("the mesh has an error: " + error);
    file_.region_first_node.push_back(first_);
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (!std::isfinite(nodes[i].x) || !std::isfinite(nodes[i].y))
        fail("node " + std::to_string(i) + " is not finite");
      file_.nodes.push_back(nodes[i]);
    }
  }

  void addCell(CellType type, const int* nodes, size_t given, int subdomain, int element, size_t index) {
    if (given != static_cast<size_t>(nodeCount(type)))
      fail(name("cell", index) + " has " + std::to_string(given) + " nodes");
    if (subdomain < 0) fail(name("cell", index) + " has subdomain " + std::to_string(subdomain));
    MeshFileCell c;
    c.type = type;
    for (size_t k = 0; k < given; ++k) c.nodes[k] = node(nodes[k], "cell", index);
    c.region = region_;
    c.subdomain = subdomain;
    c.element = element;
    c.quality = cellQuality(file_, c);
    file_.cells.push_back(c);
  }

  void addEdge(const int* nodes, const MeshBoundaryEdge& tag, size_t index) {
    if (tag.loop < 0) fail(name("boundary edge", index) + " is on loop " + std::to_string(tag.loop));
    MeshFileEdge e;
    for (int k = 0; k < file_.edgeNodeCount(); ++k) e.nodes[k] = node(nodes[k], "boundary edge", index);
    e.region = region_;
    e.loop = tag.loop;
    e.element = tag.element;
    file_.boundary.push_back(e);
  }

  void requireLength(size_t given, size_t wanted, const char* what) {
    if (given != wanted)
      fail(std::string(what) + " has " + std::to_string(given) + " entries for " + std::to_string(wanted));
  }

  MeshFile finish() {
    file_.region_first_node.push_back(static_cast<int>(file_.nodes.size()));
    return std::move(file_);
  }

  void endRegion() {
    // Gmsh's 4.1 format puts every node on an entity: the region's first subdomain surface.
    if (count_ > 0 && file_.cells.size() == first_cell_) fail("nodes but no cells");
  }

 private:
  // Messages are made only on failure: a big mesh has millions of cells.
  static std::string name(const char* kind, size_t index) { return kind + (" " + std::to_string(index)); }

  int node(int i, const char* kind, size_t index) const {
    if (i < 0 || i >= count_)
      fail(name(kind, index) + " names node " + std::to_string(i) + " of " + std::to_string(count_));
    return first_ + i;
  }

  [[noreturn]] void fail(const std::string& why) const {
    throw Error(path_ + ": region " + std::to_string(region_) + ": " + why);
  }

  const std::string& path_;
  MeshFile file_;
  int region_ = 0, first_ = 0, count_ = 0;
  size_t first_cell_ = 0;
};

}  // namespace

int nodeCount(CellType type) {
  switch (type) {
    case CellType::Triangle:
      return 3;
    case CellType::Triangle6:
      return 6;
    case CellType::Quad8:
      return 8;
  }
  return 0;
}

size_t MeshFile::textSize() const {
  // A coordinate pair with its separators, a cell's node numbers and tags, an edge's: generous widths.
  const size_t per_cell = coarse ? 100 : 56;
  return 1024 + 56 * nodes.size() + per_cell * cells.size() + 48 * boundary.size();
}

MeshFile meshFile(const std::string& path, const std::vector<Mesh>& meshes) {
  Flattener f(path, false);
  size_t nodes = 0, cells = 0, edges = 0;
  for (const Mesh& m : meshes) {
    nodes += m.nodes.size();
    cells += m.triangles.size();
    edges += m.boundary.size();
  }
  f.reserve(nodes, cells, edges);
  for (const Mesh& m : meshes) {
    f.beginRegion(m.error, m.nodes);
    f.requireLength(m.triangle_subdomain.size(), m.triangles.size(), "triangle_subdomain");
    f.requireLength(m.triangle_element.size(), m.triangles.size(), "triangle_element");
    for (size_t t = 0; t < m.triangles.size(); ++t)
      f.addCell(CellType::Triangle, m.triangles[t].data(), 3, m.triangle_subdomain[t], m.triangle_element[t],
                t);
    for (size_t e = 0; e < m.boundary.size(); ++e) {
      const int ab[2] = {m.boundary[e].a, m.boundary[e].b};
      f.addEdge(ab, m.boundary[e], e);
    }
    f.endRegion();
  }
  return f.finish();
}

MeshFile meshFile(const std::string& path, const std::vector<CoarseMesh>& meshes) {
  Flattener f(path, true);
  size_t nodes = 0, cells = 0, edges = 0;
  for (const CoarseMesh& m : meshes) {
    nodes += m.nodes.size();
    cells += m.cells.size();
    edges += m.boundary.size();
  }
  f.reserve(nodes, cells, edges);
  for (const CoarseMesh& m : meshes) {
    f.beginRegion(m.error, m.nodes);
    f.requireLength(m.cell_subdomain.size(), m.cells.size(), "cell_subdomain");
    f.requireLength(m.cell_element.size(), m.cells.size(), "cell_element");
    f.requireLength(m.boundary_tags.size(), m.boundary.size(), "boundary_tags");
    for (size_t c = 0; c < m.cells.size(); ++c) {
      const CellType type = m.cells[c].size() == 8 ? CellType::Quad8 : CellType::Triangle6;
      f.addCell(type, m.cells[c].data(), m.cells[c].size(), m.cell_subdomain[c], m.cell_element[c], c);
    }
    for (size_t e = 0; e < m.boundary.size(); ++e) f.addEdge(m.boundary[e].data(), m.boundary_tags[e], e);
    f.endRegion();
  }
  return f.finish();
}

void appendNumber(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v == 0.0 ? 0.0 : v);
  out.append(buf, r.ptr);
}

void appendInt(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string oneLine(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return out;
}

}  // namespace matmesh::io
