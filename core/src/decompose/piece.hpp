// A subdomain before it is made (decompose.cpp), so that the processing rules (rules.cpp) can merge
// pieces of one Voronoi region before any rib between them exists.
#pragma once

#include <algorithm>
#include <array>
#include <matmesh/decompose.hpp>
#include <vector>

namespace matmesh::detail {

/// Elements of one loop decomposed together (their joints artificial, DecomposeParams::smooth_joint_deg),
/// in loop order. A point along the chain is U = i + u: parameter u on member i.
struct Chain {
  std::vector<int> members;
  std::vector<double> prefix;  // length of the boundary before member i (prefix.size() = members + 1)
  /// Length along the chain between U0 ≤ U1 (linear in u on each member: lines by length, arcs by angle).
  double length(double u0, double u1) const {
    auto at = [&](double u) {
      const size_t i = std::min(static_cast<size_t>(u), members.size() - 1);
      return prefix[i] + (u - static_cast<double>(i)) * (prefix[i + 1] - prefix[i]);
    };
    return at(u1) - at(u0);
  }
};

/// Where a branch point lands on a chain: the chain parameter U and the decomposition vertex there.
struct Foot {
  double u = 0.0;
  int vertex = -1;
};

/// A subdomain of one chain's regions: boundary from foot a to foot b, rib up to top_b, the far side
/// back to top_a (edges walked v0 → v1, or ~edge for v1 → v0; none for a sector, whose tops
/// coincide), rib down to a. Pieces at a reflex vertex have a == b. `inner`: ribs removed by merging.
struct Piece {
  Foot a, b;
  int top_a = -1, top_b = -1;
  std::vector<int> far;
  int branch = -1;
  unsigned rules = 0;
  std::vector<std::array<int, 2>> inner;
};

/// The processing rules of 4.2.1 and 4.2.2 that act inside one chain's regions, on its pieces in the
/// order of its boundary (from the chain's end to its start): a narrow piece (its longer rib over its
/// length along the boundary above AR), or one whose far side is short (its length over the largest
/// radius on it below R), is merged with its neighbour across the rib they share; the rib is kept as an
/// inner column. Merges across an artificial joint count as joined short elements, merges of a reflex
/// vertex's piece as removed reflex regions. Linear in the pieces.
void mergeNarrowPieces(const MedialAxis& axis, const Decomposition& d, const Chain& chain,
                       const DecomposeParams& params, std::vector<Piece>& pieces, RuleCounts& counts);

/// Three or four: the sides of subdomain s from its boundary, ribs and far side.
int sideCount(const Subdomain& s);

/// Fig. 12's kill-edge-vertex: every MA branch on a far side shorter than R times the radius at its
/// ends is contracted to a point (clusters of them to their centroid, each vertex moved at most R/2 of
/// its radius, so the modified axis stays inside the region), the branches from the moved vertices bent
/// to follow (DecompositionEdge::shift0/1). A contraction that would leave a subdomain with no
/// boundary and no far side, make one cross itself or halve its area, is not made. The contracted
/// edges are left with no subdomain on either side, to be dropped.
void killShortBranches(const MedialAxis& axis, double R, Decomposition& d);

}  // namespace matmesh::detail
