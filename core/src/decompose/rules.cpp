// Processing of badly shaped subdomains inside one chain's Voronoi regions (Gursoy & Patrikalakis
// 1992, 4.2.1: "If a potential three-sided subdomain is very narrow, (i.e., with a small acute angle), this
// subdomain is not generated and the adjacent four-sided subdomain is merged with this three-sided
// subdomain", and 4.2.2: a short MA branch, of length below R times the largest radius on it, is merged with
// its neighbour; Figs. 10 and 11: narrow regions of short elements and of reflex vertices). Merging two
// consecutive pieces drops the rib between them (kept as an inner column): the merged piece faces a far
// side of several edges, which the mesh maps onto the boundary just as one (every point of a Voronoi
// region projects onto its element inside the region, so the strips stay inside it).
#include <algorithm>
#include <cmath>

#include "piece.hpp"

namespace matmesh::detail {

namespace {

struct Measure {
  double width = 0.0;   // along the boundary (0 at a reflex vertex)
  double height = 0.0;  // the longer rib
  double far = 0.0;     // the far side's length (chords of its edges)
  double scale = 0.0;   // the largest radius on the far side
  bool three_sided = false;
};

Measure measure(const Decomposition& d, const Chain& chain, const Piece& p) {
  Measure m;
  auto at = [&](int v) { return d.vertices[v].position; };
  m.width = chain.length(p.a.u, p.b.u);
  m.height = std::max(distance(at(p.top_a), at(p.a.vertex)), distance(at(p.top_b), at(p.b.vertex)));
  m.scale = std::max(d.vertices[p.top_a].r, d.vertices[p.top_b].r);
  for (int f : p.far) {
    const DecompositionEdge& e = d.edges[f >= 0 ? f : ~f];
    m.far += distance(at(e.v0), at(e.v1));
    m.scale = std::max({m.scale, d.vertices[e.v0].r, d.vertices[e.v1].r});
  }
  m.three_sided = m.width == 0.0 || p.far.empty() || p.top_a == p.a.vertex || p.top_b == p.b.vertex;
  return m;
}

// Whether pieces i and i + 1 may merge: they share a rib of nonzero length (the second follows the first
// along the boundary); through a rib of length zero the far side touches the boundary and a merged piece
// would pinch there. Nor when both face the same edge of the axis from its two sides (a branch between two
// members of a chain that are not neighbours, meeting the chain's regions at one point): the merged piece
// would fold along it.
bool adjacent(const std::vector<Piece>& p, size_t i) {
  if (!(i + 1 < p.size() && p[i].a.vertex == p[i + 1].b.vertex && p[i].top_a == p[i + 1].top_b &&
        p[i].top_a != p[i].a.vertex))
    return false;
  for (int f : p[i].far)
    for (int g : p[i + 1].far)
      if ((f >= 0 ? f : ~f) == (g >= 0 ? g : ~g)) return false;
  return true;
}

bool atReflexVertex(const MedialAxis& axis, const Chain& chain, const Piece& p) {
  const size_t i = std::min(static_cast<size_t>(p.a.u), chain.members.size() - 1);
  return p.a.u == p.b.u && axis.elements[chain.members[i]].kind == MatElement::Kind::ReflexVertex;
}

}  // namespace

void mergeNarrowPieces(const MedialAxis& axis, const Decomposition& d, const Chain& chain,
                       const DecomposeParams& params, std::vector<Piece>& pieces, RuleCounts& counts) {
  // Each merge removes a piece, so this ends; a piece left narrow has no neighbour to merge with.
  for (size_t i = 0; i < pieces.size();) {
    const Measure m = measure(d, chain, pieces[i]);
    const bool narrow = m.height > params.max_aspect * m.width;
    const bool short_branch = !m.three_sided && m.far < params.short_branch * m.scale;
    const bool left = i > 0 && adjacent(pieces, i - 1), right = adjacent(pieces, i);
    if (!(narrow || short_branch) || !(left || right)) {
      ++i;
      continue;
    }
    // Into the wider neighbour.
    bool into_right = right;
    if (left && right)
      into_right = measure(d, chain, pieces[i + 1]).width > measure(d, chain, pieces[i - 1]).width;
    const size_t first = into_right ? i : i - 1;
    Piece& p = pieces[first];
    const Piece& q = pieces[first + 1];
    // Which rule: the shared foot at a joint of the chain (an integer U inside it), a reflex vertex's
    // region, or a narrow or short piece of one element.
    Rule rule = m.three_sided && narrow ? Rule::MergedNarrowTriangle : Rule::MergedShortBranch;
    const double joint = p.a.u;
    if (joint == std::floor(joint) && joint > 0 && joint < static_cast<double>(chain.members.size()))
      rule = Rule::JoinedShortElements;
    if (atReflexVertex(axis, chain, pieces[i])) rule = Rule::RemovedReflexRegion;
    switch (rule) {
      case Rule::MergedShortBranch:
        counts.merged_short_branches++;
        break;
      case Rule::MergedNarrowTriangle:
        counts.merged_narrow_triangles++;
        break;
      case Rule::JoinedShortElements:
        counts.joined_short_elements++;
        break;
      case Rule::RemovedReflexRegion:
        counts.removed_reflex_regions++;
        break;
      case Rule::KilledShortBranch:  // not a merge (killShortBranches)
        break;
    }
    p.inner.push_back({p.top_a, p.a.vertex});
    p.inner.insert(p.inner.end(), q.inner.begin(), q.inner.end());
    p.a = q.a;
    p.top_a = q.top_a;
    p.far.insert(p.far.end(), q.far.begin(), q.far.end());
    if (p.branch < 0) p.branch = q.branch;
    p.rules |= q.rules | static_cast<unsigned>(rule);
    pieces.erase(pieces.begin() + static_cast<long>(first) + 1);
    i = first;  // the merged piece may still be narrow
  }
}

}  // namespace matmesh::detail
