// Small fine and coarse meshes built by hand, for the mesh writers' tests (test_mesh_io.cpp) and the
// program that writes them for the independent readers (tests/consumer/write_meshes.cpp). Coordinates
// include values without a short decimal form (1/3, 0.1 + 1) and one in scientific notation, so that a
// writer that loses precision or a reader that misparses shows.
#pragma once

#include <matmesh/mesh.hpp>

#include <string>
#include <vector>

namespace matmesh::test {

/// The unit square with its lower left corner at `at`, two triangles across the diagonal from corner 0
/// to corner 2, subdomains 0 and 1 in the Voronoi regions of MAT elements 0 (the bottom) and 2 (the top);
/// the four boundary edges are the outer loop's elements 0 to 3.
inline Mesh unitSquareMesh(Vec2 at = {0.0, 0.0}) {
  Mesh m;
  m.nodes = {at + Vec2{-1.5e-7, 2.5e-8}, at + Vec2{1.0, 0.0}, at + Vec2{1.0, 1.0}, at + Vec2{0.0, 1.0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.triangle_subdomain = {0, 1};
  m.triangle_element = {0, 2};
  m.boundary = {{0, 1, 0, 0}, {1, 2, 0, 1}, {2, 3, 0, 2}, {3, 0, 0, 3}};
  return m;
}

/// A 3 × 3 square with a square hole, nodes 0-3 the outer corners and 4-7 the hole's, eight triangles
/// joining side i of the outer loop to side i of the hole (subdomain i on the outer side, 4 + i on the
/// hole's). The hole's loop runs clockwise from corner 4 (element 0 from node 4 to node 7), so the edge
/// of side i is element 3 - i of loop 1, MAT element 7 - i.
inline Mesh squareWithHoleMesh() {
  Mesh m;
  const double lo = 1.0 / 3.0 + 0.5, hi = 2.0 / 3.0 + 1.5;
  m.nodes = {{0.0, 0.0},      {3.0, 0.0},       {3.0, 3.0}, {0.0, 3.0},
             {lo, 0.1 + 1.0}, {2.2, 0.1 + 1.0}, {2.2, hi},  {lo, hi}};
  for (int i = 0; i < 4; ++i) {
    const int o0 = i, o1 = (i + 1) % 4, h0 = 4 + i, h1 = 4 + (i + 1) % 4;
    m.triangles.push_back({o0, o1, h1});
    m.triangle_subdomain.push_back(i);
    m.triangle_element.push_back(i);
    m.triangles.push_back({o0, h1, h0});
    m.triangle_subdomain.push_back(4 + i);
    m.triangle_element.push_back(7 - i);
    m.boundary.push_back({o0, o1, 0, i});
  }
  for (int i = 0; i < 4; ++i) m.boundary.push_back({4 + (i + 1) % 4, 4 + i, 1, 3 - i});
  return m;
}

/// A coarse mesh of one eight-node quadrilateral (the square [0, 2]², its bottom side bowed down to
/// (1, -0.2)) and one six-node triangle sharing its right side (corners (2, 0), (4, 1), (2, 2)); subdomains
/// 0 and 1, MAT elements 0 and 1, the five boundary sides elements 0 to 4 of the outer loop.
inline CoarseMesh quadAndTriangleCoarseMesh() {
  CoarseMesh m;
  m.nodes = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {4, 1}, {1, -0.2}, {2, 1}, {1, 2}, {0, 1}, {3, 0.5}, {3, 1.5}};
  m.cells = {{0, 1, 2, 3, 5, 6, 7, 8}, {1, 4, 2, 9, 10, 6}};
  m.cell_subdomain = {0, 1};
  m.cell_element = {0, 1};
  m.boundary = {{0, 1, 5}, {1, 4, 9}, {4, 2, 10}, {2, 3, 7}, {3, 0, 8}};
  for (int e = 0; e < 5; ++e) m.boundary_tags.push_back({m.boundary[e][0], m.boundary[e][1], 0, e});
  return m;
}

/// A coarse mesh of two six-node triangles splitting the unit square along its diagonal from (0, 0) to
/// (1, 1), the bottom side bowed down to (0.5, -0.1): Triangle's format can hold it.
inline CoarseMesh twoTrianglesCoarseMesh() {
  CoarseMesh m;
  m.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, -0.1}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 0.5}};
  m.cells = {{0, 1, 2, 4, 5, 6}, {0, 2, 3, 6, 7, 8}};
  m.cell_subdomain = {0, 1};
  m.cell_element = {0, 2};
  m.boundary = {{0, 1, 4}, {1, 2, 5}, {2, 3, 7}, {3, 0, 8}};
  for (int e = 0; e < 4; ++e) m.boundary_tags.push_back({m.boundary[e][0], m.boundary[e][1], 0, e});
  return m;
}

/// The samples by name, fine and coarse: what the consumer test writes in every format.
struct MeshSample {
  std::string name;
  std::vector<Mesh> fine;
  std::vector<CoarseMesh> coarse;
};
inline std::vector<MeshSample> meshSamples() {
  return {
      {"unit-square", {unitSquareMesh()}, {}},
      {"square-with-hole", {squareWithHoleMesh()}, {}},
      {"two-regions", {unitSquareMesh(), unitSquareMesh({2.5, 0.0})}, {}},
      {"three-regions-one-empty", {unitSquareMesh(), Mesh{}, unitSquareMesh({2.5, 0.0})}, {}},
      {"coarse-quad-and-triangle", {}, {quadAndTriangleCoarseMesh()}},
      {"coarse-two-triangles", {}, {twoTrianglesCoarseMesh()}},
  };
}

}  // namespace matmesh::test
