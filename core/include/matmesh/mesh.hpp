// The fine triangle mesh of a decomposed region: sections 4.2.3 (nodes along the subdomains' edges at a
// spacing from the radius function, the discrete dual: MA-branch nodes mapped onto the boundary element,
// quadrilateral strips) and 4.2.4 (node counts on the strip edges by equation (11), strips triangulated
// by the largest-angle rule, smoothing, local refinement by longest-edge bisection) of Gursoy &
// Patrikalakis (1992), the second half of Algorithm 3.
#pragma once

#include <array>
#include <matmesh/decompose.hpp>
#include <string>
#include <vector>

namespace matmesh {

/// Local refinement near a boundary loop or one of its elements (`--refine-near LOOP[:ELEMENT]`) or
/// inside a box: triangles there are bisected until their longest edge is at most `factor` times the
/// size the mesh had there.
struct RefineTarget {
  int loop = -1;     // 0 the outer loop, k hole k; -1: the box instead
  int element = -1;  // index in the loop (normalised shape, as `matmesh mat` numbers them); -1 the whole loop
  Box box;           // when loop == -1
  double factor = 0.25;
  bool operator==(const RefineTarget&) const = default;
};

/// Parameters of the mesh stage, with their defaults.
struct MeshParams {
  /// Node spacing as a fraction F of the local length scale (the radius function, 4.2.3).
  double size = 0.5;
  /// Absolute upper bound on the node spacing (0: none); honoured by the spacing itself, min(F·r, H).
  double max_size = 0.0;
  /// Largest ratio of the spacings of neighbouring edges (grading).
  double grading = 1.5;
  /// Smoothing passes (Laplacian, guarded, then quality-driven); 0 leaves the strips as they are.
  int smooth = 4;
  std::vector<RefineTarget> refine;
  bool operator==(const MeshParams&) const = default;
};

/// A boundary edge of the mesh: nodes a → b with the domain on the left, on element `element` of loop
/// `loop` (the MAT element's loop and element).
struct MeshBoundaryEdge {
  int a = -1, b = -1;
  int loop = 0, element = 0;
  bool operator==(const MeshBoundaryEdge&) const = default;
};

/// A conforming triangle mesh of one region. Triangles are counter-clockwise. Every triangle knows its
/// subdomain and the MAT element of the Voronoi region holding it (spatial addressability, 4.2.1).
struct Mesh {
  std::vector<Vec2> nodes;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_subdomain;  // per triangle: index in Decomposition::subdomains
  std::vector<int> triangle_element;    // per triangle: MAT element of its Voronoi region
  std::vector<MeshBoundaryEdge> boundary;
  std::string error;  // empty on success; otherwise what went wrong and where (the rest is empty)
  bool operator==(const Mesh&) const = default;
};

/// The fine mesh of a decomposition (4.2.3, 4.2.4): linear in the number of triangles, no global search.
Mesh meshDecomposition(const MedialAxis& axis, const Decomposition& d, const MeshParams& params = {});

/// The coarse mesh: every subdomain as one second-order element, a six-node triangle or an eight-node
/// quadrilateral (Gmsh's node order: corners counter-clockwise, then the mid-side nodes, side i between
/// corners i and i+1), mid-side nodes on the curved sides (arcs, conic branches). Conforming: neighbours
/// share their corner and mid-side nodes.
struct CoarseMesh {
  std::vector<Vec2> nodes;
  std::vector<std::vector<int>> cells;  // 6 (triangle6) or 8 (quad8) node indices
  std::vector<int> cell_subdomain;
  std::vector<int> cell_element;
  /// Boundary edges as three-node lines: corner a, corner b, mid-side node.
  std::vector<std::array<int, 3>> boundary;
  std::vector<MeshBoundaryEdge>
      boundary_tags;  // loop and element of each boundary entry (a, b as in boundary)
  std::string error;
  bool operator==(const CoarseMesh&) const = default;
};
CoarseMesh coarseMesh(const MedialAxis& axis, const Decomposition& d);

/// Shape measures of a mesh (DESIGN.md --stats). Radius ratio is 2·r_in/r_circ (1 for an equilateral
/// triangle); angles in degrees.
struct MeshQuality {
  size_t nodes = 0, triangles = 0;
  double min_angle_deg = 0.0, max_angle_deg = 0.0;
  double mean_radius_ratio = 0.0, min_radius_ratio = 0.0;
  double area = 0.0;
  std::array<int, 10> radius_ratio_histogram{};  // counts in [0, 0.1), …, [0.9, 1]
  int worst_triangle = -1;                       // the one of smallest radius ratio
  bool operator==(const MeshQuality&) const = default;
};
MeshQuality meshQuality(const Mesh& mesh);
/// Radius ratio 2·r_in/r_circ of one triangle (0 for a degenerate one).
double radiusRatio(Vec2 a, Vec2 b, Vec2 c);

/// Invariants of a mesh of `shape` (the normalised region the axis was computed from, whose loops and
/// elements the boundary edges name): no inverted or degenerate
/// triangle, every interior edge in exactly two triangles and every edge in at most two, the boundary
/// edges exactly the edges in one triangle, Euler characteristic 1 − holes, mesh area equal to the
/// shape's (relative `area_tolerance`), every boundary node on the boundary (within `tolerance`,
/// absolute). Returns the problems found.
std::vector<std::string> checkMesh(const Mesh& mesh, const Shape& shape, double tolerance,
                                   double area_tolerance);

}  // namespace matmesh
