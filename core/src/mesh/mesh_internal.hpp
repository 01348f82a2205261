// Pieces of the mesh stage shared by its files (mesh.hpp): the node spacing, the improvement passes and
// the refinement, each working on a Mesh in place.
#pragma once

#include <matmesh/mesh.hpp>

#include <vector>

namespace matmesh::detail {

/// The node spacing at every decomposition vertex (4.2.3): size factor F times the local length scale
/// of the subdomains around it (the largest radius function value on each; the finest wins), at most
/// max_size, then graded so that it grows by at most grading − 1 per unit of distance along the edges.
std::vector<double> vertexSpacing(const Decomposition& d, const MeshParams& params);

/// Where a node may move: fixed (boundary, branch points, interface edges) or free inside its subdomain.
enum class NodeFreedom : unsigned char { Fixed, Free };

/// Improves the triangles in place without changing the boundary or any node marked Fixed: `passes`
/// rounds of edge flips between two triangles of the same subdomain (where the flip makes the larger of
/// their largest angles smaller) and guarded Laplacian smoothing of the free nodes (a move is kept only
/// if no incident triangle inverts and the worst incident radius ratio does not drop). Linear per pass.
void improveMesh(Mesh& mesh, const std::vector<NodeFreedom>& freedom, int passes);

/// Conforming longest-edge bisection (Rivara) of the triangles near the targets until their longest
/// edges are at most each target's factor times the spacing they had. New boundary nodes lie on the
/// boundary elements (arcs: on the circle).
void refineMesh(const MedialAxis& axis, Mesh& mesh, std::vector<NodeFreedom>& freedom,
                const std::vector<RefineTarget>& targets);

/// Largest interior angle of a triangle, radians.
double maxAngle(Vec2 a, Vec2 b, Vec2 c);

}  // namespace matmesh::detail
