// Decomposition of a region into three- and four-sided subdomains by means of its medial axis
// transform: section 4.2.1 (projection of the branch points onto the boundary elements of their Voronoi
// regions) and 4.2.2 (processing of badly shaped subdomains) of Gursoy & Patrikalakis (1992), the first
// half of Algorithm 3. The result is the coarse mesh (super finite elements for p-version analysis) and
// the skeleton the fine mesh is built on (mesh.hpp).
//
// The decomposition is a planar graph. Its vertices are the branch points of the axis and their feet on
// the boundary elements; its edges are pieces of boundary elements, MA branches (or, where a processing
// rule replaced part of the axis, straight segments) and ribs, the segments from a branch point to its
// foot, normal to the element; its faces are the subdomains. Every subdomain lies in the Voronoi region
// of one boundary element and is bounded by a piece of that element, at most two ribs and one far edge
// (an MA branch or Voronoi edge): four sides, or three where a rib has length zero (the branch point is
// on the boundary: a convex vertex) or where the element is a reflex vertex (all ribs meet there).
#pragma once

#include <array>
#include <matmesh/mat.hpp>
#include <string>
#include <utility>
#include <vector>

namespace matmesh {

/// Parameters of the decomposition stage (4.2.2), with their defaults.
struct DecomposeParams {
  /// Ratio R of an MA branch's length to the largest radius function value on it below which the branch
  /// is short (4.2.2: "e.g. R < 1/4"): the piece facing it is merged with its neighbour.
  double short_branch = 0.25;
  /// Aspect ratio AR (4.2.2; 3 in the paper) above which a piece is narrow: its longer rib over its
  /// length along the boundary. A narrow piece is merged with its neighbour.
  double max_aspect = 3.0;
  /// Joints of a loop that turn by less than this many degrees and start no MA branch are artificial
  /// (those of a curve approximated by lines and arcs, a circle drawn as a polygon): the Voronoi regions
  /// of the elements on either side are decomposed together, as one region of the chain of elements.
  double smooth_joint_deg = 10.0;
  /// Apply the processing rules: narrow pieces merged into their neighbours (4.2.1, 4.2.2), artificial
  /// joints joined. A merged subdomain faces several edges of the axis while the subdomains across them
  /// may not be merged alike, which the fine mesh handles (its nodes are shared edge by edge) but a
  /// coarse mesh of one second-order cell per subdomain cannot: the coarse mesh is made without them.
  bool merge_narrow = true;
  bool operator==(const DecomposeParams&) const = default;
};

/// A vertex of the decomposition: a branch point of the axis, or the foot of one on a boundary element.
struct DecompositionVertex {
  Vec2 position{0.0};
  double r = 0.0;         // radius function (0 on the boundary)
  int branch_point = -1;  // the axis's branch point, -1 for a foot or a vertex a rule made
  int element = -1;       // a foot: the MAT element it lies on
  bool operator==(const DecompositionVertex&) const = default;
};

/// An edge of the decomposition, from vertex v0 to v1.
struct DecompositionEdge {
  enum class Kind : unsigned char {
    Boundary,  // a piece of MAT element `element` (a line or an arc) from parameter s0 to s1
    Branch,    // a piece of MA branch `branch` (or Voronoi edge) from curve parameter s0 to s1
    Segment,   // straight: a rib (from a branch point to its foot on `element`) or a piece of the
               // approximate axis a processing rule made
  };
  Kind kind = Kind::Segment;
  int v0 = -1, v1 = -1;
  int element = -1;           // Boundary: the element; Segment as a rib: the element it is normal to
  int branch = -1;            // Branch: the MA branch
  double s0 = 0.0, s1 = 0.0;  // Boundary: 0..1 along a line, angle offset/sweep 0..1 along an arc;
                              // Branch: MaBranch curve parameters t
  Vec2 shift0{0.0}, shift1{0.0};  // Branch: how far a rule moved the end vertices off the branch's ends
                                  // (Fig. 12): the curve is bent by (1 − u)·shift0 + u·shift1
  bool rib = false;  // a rib, from a branch point (v0) down to its foot (v1) on `element`: a Segment,
                     // or a Branch normal to the element at a boundary vertex (a Voronoi edge)
  int left = -1, right = -1;  // subdomains on each side walking v0 → v1 (-1: outside the region)
  bool operator==(const DecompositionEdge&) const = default;
};

/// A processing rule of 4.2.1 and 4.2.2 that changed a subdomain (bits of Subdomain::rules).
enum class Rule : unsigned {
  MergedShortBranch = 1u << 0,     // a piece facing a short branch (R) or as narrow (AR) merged
  MergedNarrowTriangle = 1u << 1,  // a narrow three-sided piece merged into its neighbour (4.2.1)
  JoinedShortElements = 1u << 2,   // narrow regions of short elements joined across an artificial
                                   // joint (Fig. 10's narrow subregions of short boundary elements)
  RemovedReflexRegion = 1u << 3,   // a narrow region at a reflex vertex merged into its neighbours
                                   // (Fig. 11)
  KilledShortBranch = 1u << 4,     // a short MA branch on its far side contracted to a point (Fig. 12's
                                   // kill-edge-vertex)
};
const char* ruleName(Rule r);

/// A three- or four-sided subdomain. Its boundary, counter-clockwise (material on the left): `boundary`
/// (edges along the boundary from foot a to foot b, several where it crosses artificial joints; empty at
/// a reflex vertex, whose feet coincide), `rib_b` (from foot b up to the far side; -1 when of length
/// zero), `far` (the far side, walked from rib_b's end to rib_a's start: several edges where rules
/// merged pieces), `rib_a` (down to foot a; -1 when of length zero). Edges in `far` are walked v0 → v1
/// unless their index is stored as ~index. `inner` are the ribs and joint edges inside it (removed by a
/// rule), as (upper vertex, vertex on the boundary): the mesh keeps them as columns of its strips.
struct Subdomain {
  int element = -1;  // the MAT element under most of it (whose Voronoi region holds most of it)
  int branch = -1;   // the MA branch (or Voronoi edge) its far side lies on before any rule
  std::vector<int> boundary;
  int rib_a = -1, rib_b = -1;
  std::vector<int> far;  // edge indices, ~index when walked v1 → v0
  std::vector<std::array<int, 2>> inner;
  int sides = 4;                // 3 or 4
  double length_scale = 0.0;    // the largest radius function value on it (at a constriction: the
                                // radius at its initial branch point when smaller)
  std::vector<int> neighbours;  // subdomains sharing an edge, ascending
  unsigned rules = 0;           // Rule bits
  bool operator==(const Subdomain&) const = default;
};

/// What the processing rules did, for --stats and the viewer.
struct RuleCounts {
  int merged_short_branches = 0;
  int merged_narrow_triangles = 0;
  int joined_short_elements = 0;
  int removed_reflex_regions = 0;
  int killed_short_branches = 0;
  bool operator==(const RuleCounts&) const = default;
};

struct Decomposition {
  std::vector<DecompositionVertex> vertices;
  std::vector<DecompositionEdge> edges;
  std::vector<Subdomain> subdomains;
  RuleCounts rules;
  double tolerance = 0.0;  // absolute (the axis's)
  std::string error;       // empty on success; otherwise what went wrong and where (the rest is empty)
  bool operator==(const Decomposition&) const = default;
};

/// Decomposes the region of a medial axis (computed without error) into subdomains (4.2.1) and applies
/// the processing rules (4.2.2). O(n) in the size of the axis. On an inconsistency the result carries
/// `error` instead of a wrong decomposition.
Decomposition decompose(const MedialAxis& axis, const DecomposeParams& params = {});

/// The edges around a subdomain, counter-clockwise from foot a (boundary, rib_b, far side, rib_a), each
/// with whether it is walked from v0 to v1.
std::vector<std::pair<int, bool>> subdomainEdges(const Subdomain& s);

/// Point of a decomposition edge at u in [0, 1] from v0 to v1 (curve parameter linear in u; exact on
/// elements and branches).
Vec2 edgePoint(const MedialAxis& axis, const Decomposition& d, const DecompositionEdge& e, double u);

/// Invariants: index ranges, every subdomain's sides chained head to tail into a closed cycle of three or
/// four sides, positive area, edges' left/right consistent with the subdomains using them, rib end
/// points at their vertices, the subdomains' areas summing to the region's. Returns the problems found.
std::vector<std::string> checkDecomposition(const MedialAxis& axis, const Decomposition& d);

}  // namespace matmesh
