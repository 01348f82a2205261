// The decomposition (4.2.1) and the fine and coarse meshes (4.2.3, 4.2.4) by their invariants, on the
// shipped samples and on many seeded shapes: squares, regular polygons, discs, rings, parallel walls,
// L-shapes, holes a hair apart, random stars with holes, loops of lines and arcs. Every mesh must be a
// conforming triangulation of exactly the region (checkMesh: no inverted triangle, interior edges in two
// triangles, Euler characteristic, area up to the chords of arcs, boundary nodes on the boundary), and
// every decomposition must tile it with three- and four-sided subdomains (checkDecomposition).
#include <doctest/doctest.h>

#include <filesystem>
#include <map>
#include <matmesh/approximate.hpp>
#include <matmesh/io.hpp>
#include <matmesh/mesh.hpp>
#include <random>
#include <set>
#include <sstream>

#include "test_util.hpp"

using namespace matmesh;

namespace {

struct Meshed {
  Shape shape;
  MedialAxis axis;
  Decomposition decomposition;
  Mesh mesh;
};

// Shape → normalised arcs → axis → decomposition → mesh, every stage checked.
Meshed meshAndCheck(const Shape& input, const MeshParams& params = {}, const std::string& what = "") {
  Meshed m;
  m.shape = normalize(approximateCurves(input));
  m.axis = computeMedialAxis(m.shape);
  INFO(what);
  REQUIRE_MESSAGE(m.axis.error.empty(), m.axis.error);
  m.decomposition = decompose(m.axis);
  REQUIRE_MESSAGE(m.decomposition.error.empty(), m.decomposition.error);
  for (const auto& p : checkDecomposition(m.axis, m.decomposition)) FAIL_CHECK(what << ": " << p);
  m.mesh = meshDecomposition(m.axis, m.decomposition, params);
  REQUIRE_MESSAGE(m.mesh.error.empty(), m.mesh.error);
  const double diag = m.shape.boundingBox().diagonal();
  for (const auto& p : checkMesh(m.mesh, m.shape, 1e-9 * diag, 1e-9)) FAIL_CHECK(what << ": " << p);
  return m;
}

Shape roundedRectangle(Vec2 lo, Vec2 hi, double r) {
  Loop l;
  const Vec2 c[4] = {{hi.x - r, lo.y + r}, {hi.x - r, hi.y - r}, {lo.x + r, hi.y - r}, {lo.x + r, lo.y + r}};
  l.elements.push_back(Line{{lo.x + r, lo.y}, {hi.x - r, lo.y}});
  l.elements.push_back(Arc::fromAngles(c[0], r, -kPi / 2, kPi / 2));
  l.elements.push_back(Line{{hi.x, lo.y + r}, {hi.x, hi.y - r}});
  l.elements.push_back(Arc::fromAngles(c[1], r, 0, kPi / 2));
  l.elements.push_back(Line{{hi.x - r, hi.y}, {lo.x + r, hi.y}});
  l.elements.push_back(Arc::fromAngles(c[2], r, kPi / 2, kPi / 2));
  l.elements.push_back(Line{{lo.x, hi.y - r}, {lo.x, lo.y + r}});
  l.elements.push_back(Arc::fromAngles(c[3], r, kPi, kPi / 2));
  // Snap the ends exactly so the loop closes.
  for (size_t i = 0; i < l.elements.size(); ++i)
    setStartPoint(l.elements[(i + 1) % l.elements.size()], endPoint(l.elements[i]));
  return Shape{l, {}};
}

}  // namespace

TEST_CASE("mesh: every shipped sample meshes into a valid conforming mesh") {
  for (const auto& entry : std::filesystem::directory_iterator(MATMESH_ASSETS)) {
    const pipeline::Result loaded = test::prepareFile(entry.path().string());
    REQUIRE(loaded.ok());
    for (size_t k = 0; k < loaded.regions.size(); ++k) {
      const Meshed m = meshAndCheck(loaded.regions[k].shape, {}, entry.path().filename().string());
      CHECK(m.mesh.triangles.size() > 20);
      // Spatial addressability: every triangle names its subdomain and an element under it (one of the
      // subdomain's boundary, its reflex vertex for a fan).
      for (size_t t = 0; t < m.mesh.triangles.size(); ++t) {
        const int s = m.mesh.triangle_subdomain[t];
        REQUIRE(s >= 0);
        REQUIRE(s < static_cast<int>(m.decomposition.subdomains.size()));
        const Subdomain& sd = m.decomposition.subdomains[s];
        bool under = sd.element == m.mesh.triangle_element[t];
        for (int b : sd.boundary)
          under = under || m.decomposition.edges[b].element == m.mesh.triangle_element[t];
        CHECK(under);
      }
    }
  }
}

TEST_CASE("mesh: glyph outlines and CAD drawings mesh into valid conforming meshes") {
  // splines_*.dxf once left a sliver hole: two branch points at one place (a branch of length zero)
  // gave two feet and two ribs there.
  for (const char* folder : {"svg", "dxf", "mesh"}) {
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(MATMESH_TEST_DATA) + "/" + folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".svg" && ext != ".dxf" && !(ext == ".json" && std::string(folder) == "mesh")) continue;
      const pipeline::Result loaded = test::prepareFile(entry.path().string());
      REQUIRE(loaded.ok());
      for (size_t k = 0; k < loaded.regions.size(); ++k)
        meshAndCheck(loaded.regions[k].shape, {},
                     entry.path().filename().string() + " region " + std::to_string(k + 1));
    }
  }
}

TEST_CASE("decompose: short branches contracted (Fig. 12), the modified axis inside the region") {
  // Glyph outlines, curves approximated by many short elements, have runs of branches much shorter
  // than the radius. Contracted, their vertices move by at most R/2 of their radius: each stays at
  // least (1 − R/2) r from the boundary, and every side of every subdomain stays inside the region.
  const DecomposeParams params;
  int killed = 0;
  for (const char* name : {"glyph_a.svg", "glyph_g.svg", "glyph_at.svg", "word_Mesh.svg"}) {
    const pipeline::Result loaded = test::prepareFile(std::string(MATMESH_TEST_DATA) + "/svg/" + name);
    REQUIRE(loaded.ok());
    for (const auto& region : loaded.regions) {
      const Meshed m = meshAndCheck(region.shape, {}, name);
      killed += m.decomposition.rules.killed_short_branches;
      const double tol = 1e-9 * m.shape.boundingBox().diagonal();
      for (const auto& v : m.decomposition.vertices) {
        if (v.r > 0)
          CHECK(test::boundaryDistance(m.shape, v.position) >= (1 - 0.5 * params.short_branch) * v.r - tol);
      }
      for (const auto& e : m.decomposition.edges) {
        if (e.kind == DecompositionEdge::Kind::Boundary) continue;
        for (int k = 1; k < 8; ++k) {
          const Vec2 p = edgePoint(m.axis, m.decomposition, e, k / 8.0);
          CHECK_MESSAGE(m.shape.contains(p), name << ": (" << p.x << ", " << p.y << ")");
        }
      }
    }
  }
  CHECK(killed > 0);
}

TEST_CASE("mesh: reflex corners' fans are meshed ring by ring, without slivers at the corner") {
  // A fan of columns all down to the corner gave triangles there with the fan's angle over its many
  // columns (radius ratio 0.02 at --max-size of 1/240 of the side); ring by ring it keeps its shape.
  const Shape plate{test::rectangle({0, 0}, {1, 1}),
                    {test::rectangle({0.2, 0.2}, {0.45, 0.45}), test::rectangle({0.55, 0.55}, {0.8, 0.8})}};
  for (double h : {0.02, 0.005}) {
    MeshParams params;
    params.max_size = h;
    const Meshed m =
        meshAndCheck(plate, params, "plate with two square holes, max size " + std::to_string(h));
    const MeshQuality q = meshQuality(m.mesh);
    CHECK(q.min_radius_ratio > 0.4);
    CHECK(q.max_angle_deg < 130);
  }
}

TEST_CASE("mesh: squares, regular polygons, discs and rings") {
  meshAndCheck(Shape{test::rectangle({0, 0}, {1, 1}), {}}, {}, "unit square");
  for (int n : {3, 4, 5, 6, 7, 8, 12, 17, 40, 64}) {
    meshAndCheck(Shape{test::regularPolygon({0, 0}, 1, n, 0.1), {}}, {},
                 "regular " + std::to_string(n) + "-gon");
  }
  meshAndCheck(Shape{test::circle({0, 0}, 1), {}}, {}, "disc");
  meshAndCheck(Shape{test::circle({0, 0}, 2), {test::circle({0, 0}, 1)}}, {}, "concentric ring");
  meshAndCheck(Shape{test::circle({0, 0}, 2), {test::circle({0.4, 0.2}, 1)}}, {}, "eccentric ring");
  meshAndCheck(Shape{test::rectangle({-2, -2}, {2, 2}), {test::circle({0.3, 0}, 1)}}, {},
               "square with a disc hole");
  // All of the outer loop's joints are artificial and its pieces narrow: one subdomain round the whole
  // ring, whose far side does not project onto the boundary in order (its columns cross).
  meshAndCheck(
      Shape{test::regularPolygon({0, 0}, 1, 194), {test::regularPolygon({0, 0}, 0.5, 194, kPi / 194)}}, {},
      "194-gon ring");
  // A round hole small against the spacing round it: each of its two subdomains' halves of the circle
  // was one segment, a hole of two sides.
  for (double r : {0.1, 0.5})
    meshAndCheck(Shape{test::rectangle({-10, -10}, {10, 10}), {test::circle({0.3, 0.1}, r)}}, {},
                 "small round hole of radius " + std::to_string(r));
  meshAndCheck(roundedRectangle({0, 0}, {6, 3}, 0.7), {}, "rounded rectangle");
  meshAndCheck(roundedRectangle({0, 0}, {6, 2}, 0.99), {}, "nearly a stadium");
}

TEST_CASE("mesh: parallel walls, an L, holes a hair apart") {
  for (double aspect : {1.0, 1.5, 2.0, 2.3, 5.0, 20.0, 100.0}) {
    const Meshed m = meshAndCheck(Shape{test::rectangle({0, 0}, {aspect, 1}), {}}, {},
                                  "rectangle " + std::to_string(aspect));
    // At least two elements across the width everywhere: no triangle spans the strip.
    for (const auto& t : m.mesh.triangles) {
      double lo = 1, hi = 0;
      for (int k : t) {
        lo = std::min(lo, m.mesh.nodes[k].y);
        hi = std::max(hi, m.mesh.nodes[k].y);
      }
      CHECK(hi - lo < 1 - 1e-9);
    }
  }
  meshAndCheck(Shape{test::polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}), {}}, {}, "L-shape");
  for (double gap : {1e-1, 1e-3, 1e-5}) {
    meshAndCheck(
        Shape{test::rectangle({0, 0}, {4, 2}),
              {test::rectangle({0.5, 0.5}, {1.9, 1.5}), test::rectangle({1.9 + gap, 0.5}, {3.5, 1.5})}},
        {}, "holes " + std::to_string(gap) + " apart");
  }
}

namespace {

// The mesh bench's wavy star (bench/mesh_input.cpp) of n vertices on its integer grid: every joint
// turns by well under a degree.
Shape wavyStar(int n, uint32_t seed) {
  std::seed_seq seq{seed, 0u, 0x57a7u, static_cast<uint32_t>(n)};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double step = 2 * kPi / n, grid = 1073741824.0, scale = grid / 2 / 1.3;
  Loop loop;
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double a = step * (i + 0.2 * u(rng));
    const double r = 0.5 * (1 + 0.3 * std::cos(7 * a)) * (1 + 0.25 * step * u(rng));
    points.push_back(
        Vec2{std::round(grid / 2 + scale * r * std::cos(a)), std::round(grid / 2 + scale * r * std::sin(a))} /
        grid);
  }
  for (int i = 0; i < n; ++i) loop.elements.push_back(Line{points[i], points[(i + 1) % n]});
  return Shape{loop, {}};
}

}  // namespace

TEST_CASE("mesh: a finely sampled smooth star (nearly flat joints, regions of tiny elements)") {
  // At 10^4 vertices feet land a hair off vertices, branch points a hair apart give triangles of no
  // boundary, and a long thin merged subdomain folds its strips (its far side bends more than straight
  // columns can follow) and is cut into ears instead.
  meshAndCheck(wavyStar(10000, 1), {}, "wavy star of 10^4 vertices");
  // Seed 2 at 3·10^4: two branch points joined by a branch of length zero had their feet on one
  // element either side of the snap (one on the vertex, one 7e-7 off it), and the sliver between was
  // in no subdomain.
  meshAndCheck(wavyStar(30000, 2), {}, "wavy star of 3·10^4 vertices, seed 2");
}

TEST_CASE("mesh: a 10^5 wavy star (a merged subdomain whose inner ribs fan to one top)") {
  // A long thin merged subdomain whose far side goes out along one branch and back along another:
  // its far side does not project in order, and two ribs the rules kept from one top, taken in the
  // order the rules merged them, made two columns with the same ends and a hole between.
  meshAndCheck(wavyStar(100000, 1), {}, "wavy star of 10^5 vertices");
}

TEST_CASE("mesh: seeded random stars with holes") {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    INFO("seed " << seed);
    const int n = 5 + static_cast<int>(rng() % 40);
    Shape s{test::polygon(test::randomStar(rng, n, {0, 0}, 6, 10)), {}};
    const int holes = static_cast<int>(rng() % 4);
    for (int h = 0; h < holes; ++h) {
      const Vec2 c{-3.0 + 2.0 * h, 0.4 * (h % 2)};
      s.holes.push_back(test::polygon(test::randomStar(rng, 3 + static_cast<int>(rng() % 9), c, 0.3, 0.9)));
    }
    if (!test::firstError(s).empty()) continue;
    meshAndCheck(s, {}, "star seed " + std::to_string(seed));
  }
}

TEST_CASE("mesh: --size and --max-size set the spacing, deterministic output") {
  const Shape square{test::rectangle({0, 0}, {10, 10}), {}};
  const Meshed coarse = meshAndCheck(square);
  MeshParams fine;
  fine.size = 0.1;
  const Meshed finer = meshAndCheck(square, fine);
  CHECK(finer.mesh.triangles.size() > 10 * coarse.mesh.triangles.size());
  MeshParams bounded;
  bounded.max_size = 0.25;
  const Meshed m = meshAndCheck(square, bounded);
  double longest = 0.0;
  for (const auto& t : m.mesh.triangles)
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, distance(m.mesh.nodes[t[k]], m.mesh.nodes[t[(k + 1) % 3]]));
  CHECK(longest < 2.0 * 0.25);
  CHECK(meshAndCheck(square, bounded).mesh == m.mesh);
}

TEST_CASE("mesh: refinement near a hole bisects there and stays conforming") {
  const Shape plate{test::rectangle({0, 0}, {10, 6}),
                    {test::circle({3, 3}, 1), test::rectangle({6, 2}, {8, 4})}};
  const Meshed base = meshAndCheck(plate);
  MeshParams params;
  params.refine.push_back({1, -1, {}, 0.25});  // hole 1: the circle
  const Meshed refined = meshAndCheck(plate, params, "refined near hole 1");
  CHECK(refined.mesh.triangles.size() > base.mesh.triangles.size() + 50);
  // Edges on the refined hole are about a quarter as long; those on the other hole are unchanged.
  auto meanEdge = [](const Mesh& m, int loop) {
    double sum = 0;
    int count = 0;
    for (const auto& e : m.boundary) {
      if (e.loop != loop) continue;
      sum += distance(m.nodes[e.a], m.nodes[e.b]);
      ++count;
    }
    return sum / count;
  };
  CHECK(meanEdge(refined.mesh, 1) < 0.3 * meanEdge(base.mesh, 1));
  CHECK(meanEdge(refined.mesh, 2) == doctest::Approx(meanEdge(base.mesh, 2)));
  // A box: the triangles inside it get smaller.
  MeshParams boxed;
  RefineTarget box;
  box.box.add({8.5, 0.5});
  box.box.add({9.5, 5.5});
  box.factor = 0.5;
  boxed.refine.push_back(box);
  const Meshed in_box = meshAndCheck(plate, boxed, "refined in a box");
  CHECK(in_box.mesh.triangles.size() > base.mesh.triangles.size());
}

TEST_CASE("mesh: the coarse mesh is one conforming second-order cell per subdomain") {
  const Shape plate{test::rectangle({0, 0}, {10, 6}), {test::circle({3, 3}, 1)}};
  const Meshed m = meshAndCheck(plate);
  const CoarseMesh c = coarseMesh(m.axis, m.decomposition);
  REQUIRE(c.error.empty());
  CHECK(c.cells.size() == m.decomposition.subdomains.size());
  std::map<std::pair<int, int>, int> sides;  // (corner, corner) → cells using the side
  for (const auto& cell : c.cells) {
    REQUIRE((cell.size() == 6 || cell.size() == 8));
    const size_t corners = cell.size() / 2;
    for (size_t k = 0; k < corners; ++k) {
      const int a = cell[k], b = cell[(k + 1) % corners];
      sides[{std::min(a, b), std::max(a, b)}]++;
      // The mid-side node lies between its corners (on the side, which may be curved).
      const Vec2 mid = c.nodes[cell[corners + k]];
      CHECK(distance(mid, c.nodes[a]) < distance(c.nodes[a], c.nodes[b]) + 1e-9);
    }
  }
  int boundary_sides = 0;
  for (const auto& [side, count] : sides) {
    CHECK(count <= 2);
    boundary_sides += count == 1;
  }
  CHECK(boundary_sides == static_cast<int>(c.boundary.size()));
}

TEST_CASE("mesh: the checker reports a broken mesh") {
  Meshed m = meshAndCheck(Shape{test::rectangle({0, 0}, {2, 1}), {}});
  const Shape& shape = m.shape;
  Mesh flipped = m.mesh;
  std::swap(flipped.triangles[0][0], flipped.triangles[0][1]);
  CHECK_FALSE(checkMesh(flipped, shape, 1e-9, 1e-9).empty());
  Mesh holed = m.mesh;
  holed.triangles.pop_back();
  holed.triangle_subdomain.pop_back();
  holed.triangle_element.pop_back();
  CHECK_FALSE(checkMesh(holed, shape, 1e-9, 1e-9).empty());
  Mesh moved = m.mesh;
  moved.nodes[moved.boundary[0].a] += Vec2{0.0, 0.01};
  CHECK_FALSE(checkMesh(moved, shape, 1e-9, 1e-9).empty());
}
