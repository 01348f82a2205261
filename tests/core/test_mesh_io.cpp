// The mesh writers (mesh_io.hpp) on meshes built by hand (mesh_samples.hpp): the structure of every
// format's text against the mesh it came from (counts, tags, node order, full-precision coordinates),
// the refusals (unknown extension, quadrilaterals in Triangle's format, broken meshes) and that a
// failed write leaves nothing behind. tests/consumer/read_mesh.py reads the same files with meshio, gmsh
// and a parser of Triangle's format.
#include <matmesh/io.hpp>
#include <matmesh/mesh.hpp>
#include <matmesh/mesh_io.hpp>

#include "mesh_samples.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

using namespace matmesh;
using nlohmann::json;

namespace {

namespace fs = std::filesystem;

// A fresh directory per test case, removed with it.
struct TempDir {
  fs::path dir;
  explicit TempDir(const std::string& name)
      : dir(fs::temp_directory_path() / ("matmesh-mesh-io-" + std::to_string(::getpid()) + "-" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempDir() { fs::remove_all(dir); }
  std::string path(const std::string& file) const { return (dir / file).string(); }
  size_t entries() const { return std::distance(fs::directory_iterator(dir), fs::directory_iterator()); }
};

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The lines between "$NAME" and "$EndNAME".
std::vector<std::string> section(const std::string& text, const std::string& name) {
  const auto all = lines(text);
  const auto begin = std::find(all.begin(), all.end(), "$" + name);
  const auto end = std::find(all.begin(), all.end(), "$End" + name);
  REQUIRE(begin != all.end());
  REQUIRE(end != all.end());
  return {begin + 1, end};
}

std::vector<std::string> sectionNames(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& l : lines(text)) {
    if (l.rfind("$End", 0) != 0 && !l.empty() && l[0] == '$') out.push_back(l.substr(1));
  }
  return out;
}

io::MeshWriteOptions options(const std::string& version = "4.1") {
  io::MeshWriteOptions o;
  o.msh_version = version;
  o.source = "samples/shape.json";
  return o;
}

std::string written(const TempDir& t, const std::string& file, const std::vector<Mesh>& meshes,
                    const std::string& version = "4.1") {
  io::writeMesh(t.path(file), meshes, options(version));
  return readText(t.path(file));
}

std::string writtenCoarse(const TempDir& t, const std::string& file, const std::vector<CoarseMesh>& meshes,
                          const std::string& version = "4.1") {
  io::writeCoarseMesh(t.path(file), meshes, options(version));
  return readText(t.path(file));
}

// The physical names of a .msh: (dim, tag) -> name.
std::map<std::pair<int, int>, std::string> physicalNames(const std::string& text) {
  const auto s = section(text, "PhysicalNames");
  std::map<std::pair<int, int>, std::string> out;
  for (size_t i = 1; i < s.size(); ++i) {
    const auto w = words(s[i]);
    const size_t q = s[i].find('"');
    out[{std::stoi(w[0]), std::stoi(w[1])}] = s[i].substr(q + 1, s[i].rfind('"') - q - 1);
  }
  CHECK(out.size() == std::stoul(s[0]));
  return out;
}

double radiusRatioOf(const Mesh& m, int t) {
  const auto& tri = m.triangles[t];
  return radiusRatio(m.nodes[tri[0]], m.nodes[tri[1]], m.nodes[tri[2]]);
}

}  // namespace

TEST_CASE("mesh io: radius ratio is 1 for an equilateral triangle, 2(sqrt 2 - 1) for a right isosceles one") {
  CHECK(radiusRatio({0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(radiusRatio({0, 0}, {1, 0}, {0, 1}) == doctest::Approx(2 * (std::sqrt(2.0) - 1)).epsilon(1e-15));
  CHECK(radiusRatio({0, 0}, {0, 1}, {1, 0}) == radiusRatio({0, 0}, {1, 0}, {0, 1}));  // either orientation
  CHECK(radiusRatio({0, 0}, {1, 0}, {2, 0}) == 0.0);
  CHECK(radiusRatio({0, 0}, {0, 0}, {0, 0}) == 0.0);
}

TEST_CASE("mesh io: the extensions writeMesh knows") {
  for (const char* p : {"a.msh", "dir/a.b.vtu", "a.obj", "a.node", "a.svg", "a.json"})
    CHECK(io::isMeshExtension(p));
  for (const char* p : {"a.ele", "a.poly", "a", "msh", "a.msh.bak", "a.MSH"})
    CHECK_FALSE(io::isMeshExtension(p));
}

TEST_CASE("mesh io: the unit square's .msh 4.1 has its entities, one node block and tags 1..N") {
  const TempDir t("square-41");
  const Mesh m = test::unitSquareMesh();
  const std::string text = written(t, "square.msh", {m});
  CHECK(sectionNames(text) ==
        std::vector<std::string>{"MeshFormat", "PhysicalNames", "Entities", "Nodes", "Elements"});
  CHECK(section(text, "MeshFormat") == std::vector<std::string>{"4.1 0 8"});
  CHECK(physicalNames(text) ==
        std::map<std::pair<int, int>, std::string>{{{1, 1}, "outer"}, {{2, 1}, "region 1"}});

  // No points; a curve per boundary element with the loop's physical tag; a surface per subdomain.
  const auto entities = section(text, "Entities");
  REQUIRE(entities.size() == 1 + 4 + 2);
  CHECK(entities[0] == "0 4 2 0");
  CHECK(entities[1] == "1 -1.5e-07 0 0 1 2.5e-08 0 1 1 0");  // curve 1: bottom edge's box
  CHECK(words(entities[5]) ==
        std::vector<std::string>{"1", "-1.5e-07", "0", "0", "1", "1", "0", "1", "1", "0"});
  CHECK(entities[6] == "2 -1.5e-07 2.5e-08 0 1 1 0 1 1 0");

  const auto nodes = section(text, "Nodes");
  REQUIRE(nodes.size() == 2 + 4 + 4);
  CHECK(nodes[0] == "1 4 1 4");
  CHECK(nodes[1] == "2 1 0 4");  // on surface 1, the region's first
  for (int i = 0; i < 4; ++i) CHECK(nodes[2 + i] == std::to_string(i + 1));
  for (int i = 0; i < 4; ++i) {
    const auto w = words(nodes[6 + i]);
    REQUIRE(w.size() == 3);
    CHECK(std::stod(w[0]) == m.nodes[i].x);  // exact: shortest round-trip text
    CHECK(std::stod(w[1]) == m.nodes[i].y);
    CHECK(w[2] == "0");
  }

  const auto elements = section(text, "Elements");
  CHECK(elements == std::vector<std::string>{"6 6 1 6", "1 1 1 1", "1 1 2", "1 2 1 1", "2 2 3", "1 3 1 1",
                                             "3 3 4", "1 4 1 1", "4 4 1", "2 1 2 1", "5 1 2 3", "2 2 2 1",
                                             "6 1 3 4"});
}

TEST_CASE("mesh io: the square with a hole's .msh 2.2 tags every element with its loop or region") {
  const TempDir t("hole-22");
  const Mesh m = test::squareWithHoleMesh();
  const std::string text = written(t, "hole.msh", {m}, "2.2");
  CHECK(sectionNames(text) == std::vector<std::string>{"MeshFormat", "PhysicalNames", "Nodes", "Elements"});
  CHECK(section(text, "MeshFormat") == std::vector<std::string>{"2.2 0 8"});
  CHECK(physicalNames(text) == std::map<std::pair<int, int>, std::string>{
                                   {{1, 1}, "outer"}, {{1, 2}, "hole 1"}, {{2, 1}, "region 1"}});
  const auto nodes = section(text, "Nodes");
  REQUIRE(nodes.size() == 9);
  CHECK(nodes[0] == "8");
  CHECK(words(nodes[5])[0] == "5");
  CHECK(std::stod(words(nodes[5])[1]) == 1.0 / 3.0 + 0.5);
  CHECK(std::stod(words(nodes[5])[2]) == 0.1 + 1.0);

  const auto elements = section(text, "Elements");
  REQUIRE(elements.size() == 1 + 8 + 8);
  CHECK(elements[0] == "16");
  // The curves in (loop, element) order: the outer loop's four, then the hole's elements 0..3, which
  // are sides 3..0; then the eight subdomains' triangles.
  std::set<std::pair<int, int>> hole_edges;
  for (int k = 0; k < 16; ++k) {
    const auto w = words(elements[1 + k]);
    CHECK(w[0] == std::to_string(k + 1));
    CHECK(w[2] == "2");
    if (k < 8) {
      CHECK(w[1] == "1");
      CHECK(w[3] == (k < 4 ? "1" : "2"));    // physical: outer, hole 1
      CHECK(w[4] == std::to_string(k + 1));  // elementary: one curve per boundary element
      REQUIRE(w.size() == 7);
      if (k >= 4) hole_edges.insert({std::stoi(w[5]) - 1, std::stoi(w[6]) - 1});
    } else {
      CHECK(w[1] == "2");
      CHECK(w[3] == "1");
      CHECK(w[4] == std::to_string(k - 7));  // subdomain k - 8, one triangle each
      REQUIRE(w.size() == 8);
    }
  }
  CHECK(hole_edges == std::set<std::pair<int, int>>{{5, 4}, {6, 5}, {7, 6}, {4, 7}});
  // Subdomain 0's triangle is triangle 0; subdomain 4's is triangle 1 (nodes 0, 5, 4).
  CHECK(words(elements[9]) == std::vector<std::string>{"9", "2", "2", "1", "1", "1", "2", "6"});
  CHECK(words(elements[13]) == std::vector<std::string>{"13", "2", "2", "1", "5", "1", "6", "5"});
}

TEST_CASE("mesh io: two regions name their loops by region and number nodes on through both") {
  const TempDir t("two-regions");
  const std::vector<Mesh> meshes{test::unitSquareMesh(), test::unitSquareMesh({2.5, 0})};
  const std::string text = written(t, "two.msh", meshes);
  CHECK(physicalNames(text) == std::map<std::pair<int, int>, std::string>{{{1, 1}, "region 1 outer"},
                                                                          {{1, 2}, "region 2 outer"},
                                                                          {{2, 1}, "region 1"},
                                                                          {{2, 2}, "region 2"}});
  const auto entities = section(text, "Entities");
  CHECK(entities[0] == "0 8 4 0");
  CHECK(words(entities[11]).at(8) == "2");  // surface 3, region 2's first subdomain, is in region 2
  const auto nodes = section(text, "Nodes");
  CHECK(nodes[0] == "2 8 1 8");
  CHECK(nodes[1] == "2 1 0 4");
  CHECK(nodes[10] == "2 3 0 4");
  CHECK(nodes[11] == "5");
  CHECK(std::stod(words(nodes[15])[0]) == 2.5 - 1.5e-7);
  const auto elements = section(text, "Elements");
  CHECK(elements[0] == "12 12 1 12");
  // Region 2's first triangle names its nodes after region 1's.
  CHECK(std::find(elements.begin(), elements.end(), "11 5 6 7") != elements.end());

  const auto two = lines(written(t, "two.msh", meshes, "2.2"));
  CHECK(std::find(two.begin(), two.end(), "11 2 2 2 3 5 6 7") != two.end());
}

TEST_CASE("mesh io: a region whose mesh is empty keeps its number in every tag") {
  const TempDir t("empty-region");
  const std::vector<Mesh> meshes{test::unitSquareMesh(), Mesh{}, test::unitSquareMesh({2.5, 0})};
  CHECK(physicalNames(written(t, "three.msh", meshes)) ==
        std::map<std::pair<int, int>, std::string>{{{1, 1}, "region 1 outer"},
                                                   {{1, 2}, "region 3 outer"},
                                                   {{2, 1}, "region 1"},
                                                   {{2, 3}, "region 3"}});
  const auto obj = lines(written(t, "three.obj", meshes));
  const auto group2 = std::find(obj.begin(), obj.end(), "g region 2");
  REQUIRE(group2 != obj.end());
  CHECK(*(group2 + 1) == "g region 3");
  const json j = json::parse(written(t, "three.json", meshes));
  CHECK(j["region"] == json::array({1, 1, 3, 3}));
  io::writeMesh(t.path("three.node"), meshes, options());
  CHECK(lines(readText(t.path("three.ele"))).back() == "4 5 7 8 3");
}

TEST_CASE(
    "mesh io: the coarse quadrilateral and triangle as .msh: line3, triangle6 and quad8 in Gmsh's order") {
  const TempDir t("coarse-msh");
  const CoarseMesh m = test::quadAndTriangleCoarseMesh();
  const std::string text = writtenCoarse(t, "coarse.msh", {m});
  const auto elements = section(text, "Elements");
  REQUIRE(elements.size() == 1 + 5 * 2 + 2 * 2);
  CHECK(elements[0] == "7 7 1 7");
  CHECK(elements[1] == "1 1 8 1");
  CHECK(elements[2] == "1 1 2 6");  // corners, then the mid-side node
  CHECK(elements[11] == "2 1 16 1");
  CHECK(elements[12] == "6 1 2 3 4 6 7 8 9");
  CHECK(elements[13] == "2 2 9 1");
  CHECK(elements[14] == "7 2 5 3 10 11 7");
  const std::string v22 = writtenCoarse(t, "coarse.msh", {m}, "2.2");
  const auto e22 = section(v22, "Elements");
  CHECK(e22[1] == "1 8 2 1 1 1 2 6");
  CHECK(e22[6] == "6 16 2 1 1 1 2 3 4 6 7 8 9");
  CHECK(e22[7] == "7 9 2 1 2 2 5 3 10 11 7");
}

TEST_CASE("mesh io: .vtu has the nodes at z = 0, the cells and their region, subdomain, element, quality") {
  const TempDir t("vtu");
  const Mesh m = test::squareWithHoleMesh();
  const std::string text = written(t, "hole.vtu", {m});
  pugi::xml_document doc;
  REQUIRE(doc.load_string(text.c_str()));
  const auto piece = doc.select_node("/VTKFile[@type='UnstructuredGrid']/UnstructuredGrid/Piece").node();
  REQUIRE(piece);
  CHECK(piece.attribute("NumberOfPoints").as_int() == 8);
  CHECK(piece.attribute("NumberOfCells").as_int() == 8);
  auto values = [&](const char* xpath) {
    std::istringstream in(piece.select_node(xpath).node().child_value());
    std::vector<double> out;
    for (double v; in >> v;) out.push_back(v);
    return out;
  };
  const auto points = values("Points/DataArray");
  REQUIRE(points.size() == 24);
  for (int i = 0; i < 8; ++i) {
    CHECK(points[3 * i] == m.nodes[i].x);
    CHECK(points[3 * i + 1] == m.nodes[i].y);
    CHECK(points[3 * i + 2] == 0.0);
  }
  const auto connectivity = values("Cells/DataArray[@Name='connectivity']");
  REQUIRE(connectivity.size() == 24);
  for (int c = 0; c < 8; ++c) {
    for (int k = 0; k < 3; ++k) CHECK(connectivity[3 * c + k] == m.triangles[c][k]);  // from 0
  }
  CHECK(values("Cells/DataArray[@Name='offsets']") == std::vector<double>{3, 6, 9, 12, 15, 18, 21, 24});
  CHECK(values("Cells/DataArray[@Name='types']") == std::vector<double>(8, 5));
  CHECK(values("CellData/DataArray[@Name='region']") == std::vector<double>(8, 1));
  const auto subdomain = values("CellData/DataArray[@Name='subdomain']");
  const auto element = values("CellData/DataArray[@Name='element']");
  const auto quality = values("CellData/DataArray[@Name='quality']");
  REQUIRE(quality.size() == 8);
  for (int c = 0; c < 8; ++c) {
    CHECK(subdomain[c] == m.triangle_subdomain[c]);
    CHECK(element[c] == m.triangle_element[c]);
    CHECK(quality[c] == radiusRatioOf(m, c));
  }
}

TEST_CASE("mesh io: coarse .vtu cells are VTK's quadratic triangle and quadrilateral") {
  const TempDir t("coarse-vtu");
  const CoarseMesh m = test::quadAndTriangleCoarseMesh();
  pugi::xml_document doc;
  REQUIRE(doc.load_string(writtenCoarse(t, "coarse.vtu", {m}).c_str()));
  const auto cells = doc.select_node("//Cells").node();
  CHECK(std::string(cells.find_child_by_attribute("Name", "types").child_value()).find("23 22") !=
        std::string::npos);
  CHECK(std::string(cells.find_child_by_attribute("Name", "offsets").child_value()).find("8 14") !=
        std::string::npos);
  std::istringstream q(doc.select_node("//CellData/DataArray[@Name='quality']").node().child_value());
  double square = 0, triangle = 0;
  q >> square >> triangle;
  CHECK(square == doctest::Approx(1.0).epsilon(1e-15));  // the corners make a square
  CHECK(triangle == radiusRatio({2, 0}, {4, 1}, {2, 2}));
}

TEST_CASE("mesh io: .obj names the source, lists v x y 0 and one group of faces per region") {
  const TempDir t("obj");
  const auto text = lines(written(t, "two.obj", {test::unitSquareMesh(), test::unitSquareMesh({2.5, 0})}));
  REQUIRE(text.size() == 2 + 8 + 2 + 4);
  CHECK(text[0] == "# matmesh mesh of samples/shape.json");
  CHECK(text[1] == "# 8 nodes, 4 triangles, 2 regions");
  CHECK(text[2] == "v -1.5e-07 2.5e-08 0");
  CHECK(text[10] == "g region 1");
  CHECK(text[11] == "f 1 2 3");
  CHECK(text[12] == "f 1 3 4");
  CHECK(text[13] == "g region 2");
  CHECK(text[14] == "f 5 6 7");

  const auto coarse = lines(writtenCoarse(t, "coarse.obj", {test::quadAndTriangleCoarseMesh()}));
  CHECK(coarse[coarse.size() - 2] == "f 1 6 2 7 3 8 4 9");  // corner, mid-side node, corner, …
  CHECK(coarse.back() == "f 2 10 5 11 3 7");
}

TEST_CASE("mesh io: .node marks boundary nodes with loop + 1, .ele gives the region as attribute") {
  const TempDir t("triangle");
  io::writeMesh(t.path("hole.node"), {test::squareWithHoleMesh()}, options());
  const auto node = lines(readText(t.path("hole.node")));
  REQUIRE(node.size() == 2 + 8);
  CHECK(node[0] == "# matmesh mesh of samples/shape.json");
  CHECK(node[1] == "8 2 0 1");
  CHECK(node[2] == "1 0 0 1");
  CHECK(node[6] == "5 0.8333333333333333 1.1 2");
  const auto ele = lines(readText(t.path("hole.ele")));
  REQUIRE(ele.size() == 2 + 8);
  CHECK(ele[1] == "8 3 1");
  CHECK(ele[2] == "1 1 2 6 1");
  CHECK(ele[3] == "2 1 6 5 1");

  // Two regions: the second region's triangles have attribute 2, its outer loop marker 1.
  io::writeMesh(t.path("two.node"), {test::unitSquareMesh(), test::unitSquareMesh({2.5, 0})}, options());
  CHECK(lines(readText(t.path("two.ele"))).back() == "4 5 7 8 2");
  CHECK(lines(readText(t.path("two.node"))).back() == "8 2.5 1 1");
}

TEST_CASE("mesh io: six-node triangles in .ele follow Triangle: mid-sides opposite corners 1, 2, 3") {
  const TempDir t("triangle6");
  io::writeCoarseMesh(t.path("coarse.node"), {test::twoTrianglesCoarseMesh()}, options());
  const auto ele = lines(readText(t.path("coarse.ele")));
  REQUIRE(ele.size() == 4);
  CHECK(ele[1] == "2 6 1");
  // Cell 0 is corners 0 1 2 with mid-sides 4 (0-1), 5 (1-2), 6 (2-0): Triangle wants 5, 6, 4 after them.
  CHECK(ele[2] == "1 1 2 3 6 7 5 1");
  CHECK(ele[3] == "2 1 3 4 8 9 7 1");
  const auto node = lines(readText(t.path("coarse.node")));
  CHECK(node[1] == "9 2 0 1");
  CHECK(node[6] == "5 0.5 -0.1 1");  // a mid-side node on the boundary is marked too
  CHECK(node[8] == "7 0.5 0.5 0");
}

TEST_CASE("mesh io: a coarse mesh with a quadrilateral cannot be written as .node, and nothing is") {
  const TempDir t("triangle-quad");
  const std::string path = t.path("coarse.node");
  try {
    io::writeCoarseMesh(path, {test::quadAndTriangleCoarseMesh()}, options());
    FAIL("no error");
  } catch (const io::Error& e) {
    CHECK(std::string(e.what()).rfind(path + ": Triangle's format has no quadrilaterals", 0) == 0);
  }
  CHECK(t.entries() == 0);
}

TEST_CASE("mesh io: .svg outlines every cell filled by quality, draws the boundary, and is upright") {
  const TempDir t("svg");
  const Mesh m = test::squareWithHoleMesh();
  pugi::xml_document doc;
  REQUIRE(doc.load_string(written(t, "hole.svg", {m}).c_str()));
  CHECK(std::string(doc.select_node("/svg/title").node().child_value()) == "samples/shape.json");
  const auto cells = doc.select_nodes("//g[@id='cells']/polygon");
  REQUIRE(cells.size() == 8);
  std::set<std::string> fills;
  for (const auto& c : cells) fills.insert(c.node().attribute("fill").value());
  CHECK(fills.size() > 1);  // the qualities differ
  const auto boundary = doc.select_node("//g[@id='boundary']");
  REQUIRE(boundary);
  CHECK(boundary.node().attribute("stroke-width").as_double() >
        doc.select_node("//g[@id='cells']").node().attribute("stroke-width").as_double());
  CHECK(std::string(boundary.node().child("path").attribute("d").value()).size() > 0);
  CHECK(doc.select_node("//g[@id='legend']"));
  // Node 0 (0, 0) is the first triangle's first point; node 3 (0, 3) lies above it: a smaller SVG y.
  std::istringstream first(cells[0].node().attribute("points").value());
  double x0, y0, x1, y1, x2, y2;
  char comma;
  first >> x0 >> comma >> y0 >> x1 >> comma >> y1 >> x2 >> comma >> y2;
  std::istringstream fourth(cells[6].node().attribute("points").value());  // triangle (3, 0, 4)
  double x3, y3;
  fourth >> x3 >> comma >> y3;
  CHECK(x3 == doctest::Approx(x0));
  CHECK(y3 < y0);
  CHECK(y1 == doctest::Approx(y0));

  pugi::xml_document coarse;
  REQUIRE(coarse.load_string(writtenCoarse(t, "coarse.svg", {test::quadAndTriangleCoarseMesh()}).c_str()));
  const auto polygons = coarse.select_nodes("//g[@id='cells']/polygon");
  REQUIRE(polygons.size() == 2);
  CHECK(words(polygons[0].node().attribute("points").value()).size() == 8);
  CHECK(words(polygons[1].node().attribute("points").value()).size() == 6);
}

TEST_CASE("mesh io: .json holds the nodes, triangles, their tags and the boundary as documented") {
  const TempDir t("json");
  const std::vector<Mesh> meshes{test::squareWithHoleMesh(), test::unitSquareMesh({5, 0})};
  const json j = json::parse(written(t, "two.json", meshes));
  CHECK(j["format"] == "matmesh-mesh");
  CHECK(j["version"] == 1);
  CHECK(j["file"] == "samples/shape.json");
  REQUIRE(j["nodes"].size() == 12);
  REQUIRE(j["triangles"].size() == 10);
  CHECK_FALSE(j.contains("cells"));
  for (int i = 0; i < 8; ++i) {
    CHECK(j["nodes"][i][0].get<double>() == meshes[0].nodes[i].x);
    CHECK(j["nodes"][i][1].get<double>() == meshes[0].nodes[i].y);
  }
  CHECK(j["nodes"][8][0].get<double>() == 5 - 1.5e-7);
  CHECK(j["triangles"][9] == json::array({8, 10, 11}));
  CHECK(j["region"] == json::array({1, 1, 1, 1, 1, 1, 1, 1, 2, 2}));
  CHECK(j["subdomain"] == json::array({0, 4, 1, 5, 2, 6, 3, 7, 0, 1}));
  CHECK(j["element"] == json::array({0, 7, 1, 6, 2, 5, 3, 4, 0, 2}));
  REQUIRE(j["boundary"].size() == 12);
  CHECK(j["boundary"][4] == json{{"nodes", {5, 4}}, {"loop", 1}, {"element", 3}, {"region", 1}});
  CHECK(j["boundary"][11] == json{{"nodes", {11, 8}}, {"loop", 0}, {"element", 3}, {"region", 2}});

  const json c = json::parse(writtenCoarse(t, "coarse.json", {test::quadAndTriangleCoarseMesh()}));
  CHECK_FALSE(c.contains("triangles"));
  CHECK(c["cells"] == json::array({json::array({0, 1, 2, 3, 5, 6, 7, 8}), json::array({1, 4, 2, 9, 10, 6})}));
  CHECK(c["boundary"][0]["nodes"] == json::array({0, 1, 5}));
}

TEST_CASE("mesh io: every format is byte-identical when written twice") {
  const TempDir t("deterministic");
  for (const std::string ext : {".msh", ".vtu", ".obj", ".node", ".svg", ".json"}) {
    CAPTURE(ext);
    io::writeMesh(t.path("a" + ext), {test::squareWithHoleMesh(), test::unitSquareMesh({4, 0})}, options());
    io::writeMesh(t.path("b" + ext), {test::squareWithHoleMesh(), test::unitSquareMesh({4, 0})}, options());
    CHECK(readText(t.path("a" + ext)) == readText(t.path("b" + ext)));
    io::writeCoarseMesh(t.path("c" + ext), {test::twoTrianglesCoarseMesh()}, options());
    io::writeCoarseMesh(t.path("d" + ext), {test::twoTrianglesCoarseMesh()}, options());
    CHECK(readText(t.path("c" + ext)) == readText(t.path("d" + ext)));
  }
  CHECK(readText(t.path("a.ele")) == readText(t.path("b.ele")));
}

TEST_CASE("mesh io: refusals name the file and write nothing") {
  const TempDir t("refusals");
  auto error = [&](const std::string& file, const std::vector<Mesh>& meshes,
                   const std::string& version = "4.1") {
    try {
      io::writeMesh(t.path(file), meshes, options(version));
    } catch (const io::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string unknown = error("square.stl", {test::unitSquareMesh()});
  CHECK(unknown.rfind(t.path("square.stl") + ": unknown mesh format \".stl\"", 0) == 0);
  CHECK(error("square", {test::unitSquareMesh()}).find("unknown mesh format (no extension)") !=
        std::string::npos);
  CHECK(error("square.msh", {test::unitSquareMesh()}, "3.0").find("unknown .msh version \"3.0\"") !=
        std::string::npos);

  Mesh failed;
  failed.error = "strip 3 did not close";
  CHECK(error("a.vtu", {test::unitSquareMesh(), failed}) ==
        t.path("a.vtu") + ": region 2: the mesh has an error: strip 3 did not close");
  Mesh out_of_range = test::unitSquareMesh();
  out_of_range.triangles[1][2] = 4;
  CHECK(error("a.obj", {out_of_range}) == t.path("a.obj") + ": region 1: cell 1 names node 4 of 4");
  Mesh short_tags = test::unitSquareMesh();
  short_tags.triangle_element.pop_back();
  CHECK(error("a.json", {short_tags}) ==
        t.path("a.json") + ": region 1: triangle_element has 1 entries for 2");
  Mesh nan = test::unitSquareMesh();
  nan.nodes[2].y = std::nan("");
  CHECK(error("a.msh", {nan}) == t.path("a.msh") + ": region 1: node 2 is not finite");
  Mesh bare;
  bare.nodes = {{0, 0}};
  CHECK(error("a.msh", {bare}) == t.path("a.msh") + ": region 1: nodes but no cells");
  CHECK(t.entries() == 0);

  // An empty input is not an error: its files hold no nodes.
  io::writeMesh(t.path("empty.msh"), {}, options());
  CHECK(section(readText(t.path("empty.msh")), "Nodes") == std::vector<std::string>{"0 0 0 0"});
}

TEST_CASE("mesh io: a failed write leaves neither a .part file nor half of a .node / .ele pair") {
  const TempDir t("failed-write");
  const std::string missing = t.path("no-such-dir/out.msh");
  CHECK_THROWS_AS(io::writeMesh(missing, {test::unitSquareMesh()}, options()), io::Error);
  CHECK(t.entries() == 0);

  // The .ele's place is taken by a directory that is not empty, so its rename fails after the .node's.
  fs::create_directories(t.path("pair.ele/inside"));
  CHECK_THROWS_AS(io::writeMesh(t.path("pair.node"), {test::unitSquareMesh()}, options()), io::Error);
  CHECK_FALSE(fs::exists(t.path("pair.node")));
  CHECK_FALSE(fs::exists(t.path("pair.node.part")));
  CHECK_FALSE(fs::exists(t.path("pair.ele.part")));
  CHECK(t.entries() == 1);
}
