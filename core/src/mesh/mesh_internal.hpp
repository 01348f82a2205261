// Pieces of the mesh stage shared by its files (mesh.hpp): the node spacing, the improvement passes and
// the refinement, each working on a Mesh in place.
#pragma once

#include <array>
#include <functional>
#include <matmesh/mesh.hpp>
#include <vector>

namespace matmesh::detail {

/// The node spacing at every decomposition vertex (4.2.3): size factor F times the local length scale
/// of the subdomains around it (the largest radius function value on each; the finest wins), at most
/// max_size, then graded so that it grows by at most grading − 1 per unit of distance along the edges.
std::vector<double> vertexSpacing(const Decomposition& d, const MeshParams& params);

/// Where a node may move: nowhere (branch points, corners), anywhere inside its subdomain, or along the
/// decomposition edge it lies on (a rib, a far side, a piece of the boundary element), between its
/// neighbours on that edge, so every triangle stays in its subdomain and boundary nodes on the boundary.
enum class NodeFreedom : unsigned char { Fixed, Free, Slide };

/// A sliding node: its edge, its parameter u on it (edgePoint's), and its neighbours along the edge.
struct Slide {
  int edge = -1;
  double u = 0.0;
  int prev = -1, next = -1;
};

/// How every node of a mesh being built may move.
struct NodeMotion {
  std::vector<NodeFreedom> freedom;
  std::vector<Slide> slide;  // per node, meaningful where freedom is Slide
  void add(NodeFreedom f, Slide s = {}) {
    freedom.push_back(f);
    slide.push_back(s);
  }
};

/// The point at parameter u of decomposition edge `edge` (edgePoint).
using EdgeCurve = std::function<Vec2(int edge, double u)>;

/// Improves the triangles in place without changing the boundary or any Fixed node: `passes` rounds of
/// edge flips between two triangles of the same subdomain (where they are not locally Delaunay) and
/// guarded Laplacian smoothing of the free and sliding nodes (a move is kept only if no incident
/// triangle inverts and the worst incident radius ratio rises, or none falls below min(the worst, 1/2)
/// while their mean rises). Linear per pass.
void improveMesh(Mesh& mesh, NodeMotion& motion, int passes, const EdgeCurve& curve);

/// Conforming longest-edge bisection (Rivara) of the triangles near the targets until their longest
/// edges are at most each target's factor times the spacing they had. New boundary nodes lie on the
/// boundary elements (arcs: on the circle).
void refineMesh(const MedialAxis& axis, Mesh& mesh, NodeMotion& motion,
                const std::vector<RefineTarget>& targets);

/// Triangles (indices into `polygon`) of a simple counter-clockwise polygon by ear clipping, the ear of
/// best radius ratio first; empty when no ear is left (the polygon is not simple). O(n²).
std::vector<std::array<int, 3>> clipEars(const std::vector<Vec2>& polygon);
/// Largest interior angle of a triangle, radians.
double maxAngle(Vec2 a, Vec2 b, Vec2 c);

}  // namespace matmesh::detail
