// The traced Voronoi diagram of the interior, before it becomes a MedialAxis (Gursoy & Patrikalakis
// 3.3-3.4): nodes are branch points and boundary vertices, edges are bisector pieces between them.
// Internal to the mat stage: trace.cpp builds it, assemble.cpp turns it into branches, branch point
// kinds, offset stages and Voronoi regions.
#pragma once

#include "sites.hpp"

namespace matmesh::mat {

struct DiagramNode {
  Vec2 x;
  double r = 0.0;
  /// Elements at distance r, counter-clockwise around x. A boundary vertex lists the element starting
  /// there first and the one ending there last (a reflex vertex element between them).
  std::vector<int> elements;
  bool boundary = false;
};

struct DiagramEdge {
  int from = -1, to = -1;
  int left = -1, right = -1;  // elements on either side, walking from `from` to `to`
  Bisector bis;
  double t_from = 0.0, t_to = 0.0;
};

struct Diagram {
  std::vector<DiagramNode> nodes;
  std::vector<DiagramEdge> edges;
};

/// Branches (split at interior minima of r: initial branch points), branch point kinds from the radius
/// function, Voronoi edges (at reflex and flat vertices and above-TA convex vertices), offset stages
/// and the half-edge regions. `tol` is the absolute tolerance of the tracing.
MedialAxis assemble(std::vector<MatElement> elements, const Diagram& d, double tol, const MatParams& params);

}  // namespace matmesh::mat
