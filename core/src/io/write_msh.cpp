// Gmsh's .msh, ASCII, version 4.1 (the default) or 2.2 (MFEM and older readers), of the meshes of one
// input (mesh_io.hpp).
//
// Physical groups: a surface per region, tag K and name "region K"; a curve per boundary loop of each
// region, "outer" and "hole J" ("region K outer", "region K hole J" when the file has several regions),
// tags 1, 2, … in the order of (region, loop). Elementary entities: a surface per subdomain, tags 1, 2, …
// in the order of (region, subdomain), and a curve per boundary element, tags 1, 2, … in the order of
// (region, loop, element); each carries the one physical tag of its region or loop. There are no point
// entities and no bounding entities: the mesh is discrete, and both gmsh and meshio read it so.
//
// Nodes have tags 1..N, the node's index + 1 in every format. In 4.1 every node must sit on an entity,
// and its tags be listed in one block per entity; putting each region's nodes on that region's first
// surface keeps one block per region and the tags ascending through the file, so that a reader which
// keeps the file's order (meshio) numbers them as gmsh does. Elements have tags 1..E in the order of the
// entities, curves first: each curve's boundary edges (lines, or three-node lines in a coarse mesh) in
// mesh order, then each surface's cells (triangles; or six-node triangles, then eight-node
// quadrilaterals) in mesh order; 2.2 lists the same elements in the same order with the same tags,
// each with its physical and its elementary tag.
#include "mesh_file.hpp"

#include <map>
#include <tuple>

namespace matmesh::io {
namespace {

struct PhysicalGroup {
  int dim = 0, tag = 0;
  std::string name;
};

struct Entity {
  int tag = 0, physical = 0;
  Box box;
  std::vector<int> members;  // boundary edge or cell indices, in mesh order
};

struct Layout {
  std::vector<PhysicalGroup> physical;  // curves, then surfaces
  std::vector<Entity> curves, surfaces;
  std::vector<int> region_surface;  // the first surface of each region (index region - 1)
};

int gmshType(CellType t) {
  switch (t) {
    case CellType::Triangle:
      return 2;
    case CellType::Triangle6:
      return 9;
    case CellType::Quad8:
      return 16;
  }
  return 0;
}

int gmshEdgeType(const MeshFile& f) { return f.coarse ? 8 : 1; }

Layout layout(const MeshFile& f) {
  Layout out;
  std::map<std::tuple<int, int, int>, std::vector<int>> curves;  // (region, loop, element)
  std::map<std::pair<int, int>, int> loops;                      // (region, loop) -> physical tag
  for (int e = 0; e < static_cast<int>(f.boundary.size()); ++e) {
    const MeshFileEdge& b = f.boundary[e];
    curves[{b.region, b.loop, b.element}].push_back(e);
    loops[{b.region, b.loop}] = 0;
  }
  for (auto& [key, tag] : loops) {
    tag = static_cast<int>(out.physical.size()) + 1;
    const std::string prefix = f.regions > 1 ? "region " + std::to_string(key.first) + " " : "";
    out.physical.push_back(
        {1, tag, prefix + (key.second == 0 ? "outer" : "hole " + std::to_string(key.second))});
  }
  for (auto& [key, members] : curves) {
    Entity c{static_cast<int>(out.curves.size()) + 1,
             loops.at({std::get<0>(key), std::get<1>(key)}),
             {},
             std::move(members)};
    for (int e : c.members) {
      for (int k = 0; k < f.edgeNodeCount(); ++k) c.box.add(f.nodes[f.boundary[e].nodes[k]]);
    }
    out.curves.push_back(std::move(c));
  }

  std::map<std::pair<int, int>, std::vector<int>> surfaces;  // (region, subdomain)
  for (int c = 0; c < static_cast<int>(f.cells.size()); ++c)
    surfaces[{f.cells[c].region, f.cells[c].subdomain}].push_back(c);
  out.region_surface.assign(f.regions, 0);
  for (auto& [key, members] : surfaces) {
    Entity s{static_cast<int>(out.surfaces.size()) + 1, key.first, {}, std::move(members)};
    for (int c : s.members) {
      const MeshFileCell& cell = f.cells[c];
      for (int k = 0; k < nodeCount(cell.type); ++k) s.box.add(f.nodes[cell.nodes[k]]);
    }
    if (out.region_surface[key.first - 1] == 0) {
      out.region_surface[key.first - 1] = s.tag;
      out.physical.push_back({2, key.first, "region " + std::to_string(key.first)});
    }
    out.surfaces.push_back(std::move(s));
  }
  return out;
}

// A block of elements of one type on one entity, as the 4.1 format groups them.
struct Block {
  int dim = 0, entity = 0, type = 0;
  std::vector<int> members;
};

std::vector<Block> blocks(const MeshFile& f, const Layout& l) {
  std::vector<Block> out;
  for (const Entity& c : l.curves) out.push_back({1, c.tag, gmshEdgeType(f), c.members});
  for (const Entity& s : l.surfaces) {
    for (CellType t : {CellType::Triangle, CellType::Triangle6, CellType::Quad8}) {
      Block b{2, s.tag, gmshType(t), {}};
      for (int c : s.members) {
        if (f.cells[c].type == t) b.members.push_back(c);
      }
      if (!b.members.empty()) out.push_back(std::move(b));
    }
  }
  return out;
}

void appendLine(std::string& out, std::initializer_list<long long> values) {
  bool first = true;
  for (long long v : values) {
    if (!first) out += ' ';
    appendInt(out, v);
    first = false;
  }
  out += '\n';
}

void appendXyz(std::string& out, Vec2 p) {
  appendNumber(out, p.x);
  out += ' ';
  appendNumber(out, p.y);
  out += " 0";
}

// The element's node tags after its element tag (and, in 2.2, its type and tags).
void appendNodes(std::string& out, const MeshFile& f, const Block& b, int member) {
  if (b.dim == 1) {
    for (int k = 0; k < f.edgeNodeCount(); ++k) {
      out += ' ';
      appendInt(out, f.boundary[member].nodes[k] + 1);
    }
  } else {
    const MeshFileCell& c = f.cells[member];
    for (int k = 0; k < nodeCount(c.type); ++k) {
      out += ' ';
      appendInt(out, c.nodes[k] + 1);
    }
  }
  out += '\n';
}

void appendPhysicalNames(std::string& out, const Layout& l) {
  if (l.physical.empty()) return;
  out += "$PhysicalNames\n";
  appendLine(out, {static_cast<long long>(l.physical.size())});
  for (const PhysicalGroup& g : l.physical) {
    appendInt(out, g.dim);
    out += ' ';
    appendInt(out, g.tag);
    out += " \"" + g.name + "\"\n";
  }
  out += "$EndPhysicalNames\n";
}

void appendEntity(std::string& out, const Entity& e) {
  appendInt(out, e.tag);
  for (Vec2 p : {e.box.min, e.box.max}) {
    out += ' ';
    appendXyz(out, p);
  }
  out += " 1 ";
  appendInt(out, e.physical);
  out += " 0\n";
}

std::string msh41(const MeshFile& f, const Layout& l, const std::vector<Block>& bs) {
  std::string out;
  out.reserve(f.textSize());
  out += "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  appendPhysicalNames(out, l);
  out += "$Entities\n";
  appendLine(out, {0, static_cast<long long>(l.curves.size()), static_cast<long long>(l.surfaces.size()), 0});
  for (const Entity& c : l.curves) appendEntity(out, c);
  for (const Entity& s : l.surfaces) appendEntity(out, s);
  out += "$EndEntities\n$Nodes\n";
  const long long n = static_cast<long long>(f.nodes.size());
  int node_blocks = 0;
  for (int r = 0; r < f.regions; ++r) node_blocks += f.region_first_node[r + 1] > f.region_first_node[r];
  appendLine(out, {node_blocks, n, n > 0 ? 1 : 0, n});
  for (int r = 0; r < f.regions; ++r) {
    const int first = f.region_first_node[r], end = f.region_first_node[r + 1];
    if (end == first) continue;
    appendLine(out, {2, l.region_surface[r], 0, end - first});
    for (int i = first; i < end; ++i) appendLine(out, {i + 1});
    for (int i = first; i < end; ++i) {
      appendXyz(out, f.nodes[i]);
      out += '\n';
    }
  }
  out += "$EndNodes\n$Elements\n";
  long long elements = 0;
  for (const Block& b : bs) elements += static_cast<long long>(b.members.size());
  appendLine(out, {static_cast<long long>(bs.size()), elements, elements > 0 ? 1 : 0, elements});
  long long tag = 0;
  for (const Block& b : bs) {
    appendLine(out, {b.dim, b.entity, b.type, static_cast<long long>(b.members.size())});
    for (int m : b.members) {
      appendInt(out, ++tag);
      appendNodes(out, f, b, m);
    }
  }
  out += "$EndElements\n";
  return out;
}

std::string msh22(const MeshFile& f, const Layout& l, const std::vector<Block>& bs) {
  std::string out;
  out.reserve(f.textSize());
  out += "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  appendPhysicalNames(out, l);
  out += "$Nodes\n";
  appendLine(out, {static_cast<long long>(f.nodes.size())});
  for (size_t i = 0; i < f.nodes.size(); ++i) {
    appendInt(out, static_cast<long long>(i) + 1);
    out += ' ';
    appendXyz(out, f.nodes[i]);
    out += '\n';
  }
  out += "$EndNodes\n$Elements\n";
  long long elements = 0;
  for (const Block& b : bs) elements += static_cast<long long>(b.members.size());
  appendLine(out, {elements});
  long long tag = 0;
  for (const Block& b : bs) {
    const Entity& e = (b.dim == 1 ? l.curves : l.surfaces)[b.entity - 1];
    for (int m : b.members) {
      appendInt(out, ++tag);
      out += ' ';
      appendInt(out, b.type);
      out += " 2 ";
      appendInt(out, e.physical);
      out += ' ';
      appendInt(out, e.tag);
      appendNodes(out, f, b, m);
    }
  }
  out += "$EndElements\n";
  return out;
}

}  // namespace

std::string mshText(const MeshFile& file, const std::string& version) {
  const Layout l = layout(file);
  const std::vector<Block> bs = blocks(file, l);
  return version == "2.2" ? msh22(file, l, bs) : msh41(file, l, bs);
}

}  // namespace matmesh::io
