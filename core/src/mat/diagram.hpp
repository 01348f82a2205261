// The traced Voronoi diagram of the interior, before it becomes a MedialAxis (Gursoy & Patrikalakis
// 3.3-3.4): nodes are branch points and boundary vertices, edges are bisector pieces between them.
// Internal to the mat stage: trace.cpp builds it, assemble.cpp turns it into branches, branch point
// kinds, offset stages and Voronoi regions.
#pragma once

#include "../geometry/huge_pages.hpp"
#include "sites.hpp"

#include <boost/container/small_vector.hpp>

#include <cmath>
#include <vector>

namespace matmesh::mat {

/// Joints turning by less than this (radians) are flat (G1, as between the arcs of a biarc): no reflex
/// vertex element, and the Voronoi edge there is the common normal.
constexpr double kFlatAngle = 1e-9;

/// Two points closer than `near(tol)` are one branch point (tol: the absolute tolerance of the tracing).
inline double near(double tol) { return 8 * tol; }

/// How far apart two computed positions of one Voronoi vertex of radius r may lie where the vertex is
/// ill-conditioned (nearly parallel bisectors, a nearly flat reflex or biarc joint, a near-regular
/// polygon): an element admitted at distance r + near from one position lies on a disc through the
/// other, which differs to second order, by up to sqrt(2 r near) along the branch. The tracer takes
/// positions this close, sharing three elements, as one vertex; a branch then ends this close to it.
inline double vertexSpread(double r, double tol) {
  return 2 * std::sqrt(2 * std::max(r, near(tol)) * near(tol));
}

/// The turn from tangent t0 to tangent t1, in (-π, π]: positive to the left (convex with the material
/// on the left), negative to the right (reflex).
inline double turn(Vec2 t0, Vec2 t1) { return std::atan2(cross(t0, t1), dot(t0, t1)); }

/// Unit tangent of a MAT element (line or arc) at its start or end.
Vec2 unitTangent(const MatElement& e, bool at_end);

/// The turn at the joint where element p ends and q starts (see turn).
inline double jointTurn(const MatElement& p, const MatElement& q) {
  return turn(unitTangent(p, true), unitTangent(q, false));
}

/// Whether elements a and b are neighbours on their loop meeting at a flat joint; `at` gets the joint
/// (of two, as for two half circles, the one nearer `near`).
bool flatJoint(const std::vector<MatElement>& el, int a, int b, Vec2 near, Vec2* at);

/// The elements about a node: two or three at almost every one, kept inline (one allocation less per
/// node; the allocations cost a tenth of the tracing where every node had its own).
using NodeElements = boost::container::small_vector<int, 4>;

struct DiagramNode {
  Vec2 x;
  double r = 0.0;
  /// Elements at distance r, counter-clockwise around x. A boundary vertex lists the element starting
  /// there first and the one ending there last (a reflex vertex element between them).
  NodeElements elements;
  bool boundary = false;
};

/// The elements on either side of an edge, walking from its start to its end.
struct EdgeSides {
  int left = -1, right = -1;
};

/// Edges are the branches as traced, start to end (voronoi_edge not yet decided), sides[i] the sides of
/// edges[i]: the MedialAxis takes them over, so that the branches are not held twice. vertex_node[e] is
/// the boundary node at the end of element e (a reflex vertex element's own), -1 where there is none.
struct Diagram {
  HugeVector<DiagramNode> nodes;
  std::vector<MaBranch> edges;
  std::vector<EdgeSides> sides;
  HugeVector<int> vertex_node;
};

/// Branches (split at interior minima of r: initial branch points), branch point kinds from the radius
/// function, Voronoi edges (at reflex and flat vertices and above-TA convex vertices), offset stages
/// and the half-edge regions. `tol` is the absolute tolerance of the tracing. On failure the axis has
/// the error and the elements. The elements and the diagram are in the frame whose origin is `frame`
/// (see computeMedialAxis): the messages name positions of the shape.
MedialAxis assemble(std::vector<MatElement> elements, Diagram d, double tol, const MatParams& params,
                    Vec2 frame);

}  // namespace matmesh::mat
