// A subdomain before it is made (decompose.cpp), so that the processing rules (rules.cpp) can merge
// pieces of one Voronoi region before any rib between them exists.
#pragma once

#include <matmesh/decompose.hpp>

#include <vector>

namespace matmesh::detail {

/// Where a branch point lands on a region's element: the parameter and the decomposition vertex there.
struct Foot {
  double u = 0.0;
  int vertex = -1;
};

/// A subdomain of one region: boundary from foot a to foot b, rib up to top_b, the far side back to
/// top_a (edges walked v0 → v1, or ~edge for v1 → v0; none for a sector, whose tops coincide), rib
/// down to a. A reflex vertex's pieces have a == b.
struct Piece {
  Foot a, b;
  int top_a = -1, top_b = -1;
  std::vector<int> far;
  int branch = -1;
  unsigned rules = 0;
};

/// The processing rules of 4.2.1 and 4.2.2 that act inside one Voronoi region, on its pieces in the
/// order of its boundary (from the element's end to its start): a narrow three-sided piece (its height
/// over the length of its boundary above AR) is merged with its neighbour (Rule::MergedNarrowTriangle),
/// and so is a four-sided piece as narrow, or whose far side is short (its length over the largest
/// radius on it below R, Rule::MergedShortBranch). The rib between two merged pieces is never made. Linear in the pieces.
void mergeNarrowPieces(const MedialAxis& axis, const Decomposition& d, int element,
                       const DecomposeParams& params, std::vector<Piece>& pieces, RuleCounts& counts);

}  // namespace matmesh::detail
