// Processing of badly shaped subdomains inside one Voronoi region (Gursoy & Patrikalakis 1992, 4.2.1:
// "If a potential three-sided subdomain is very narrow, (i.e., with a small acute angle), this subdomain
// is not generated and the adjacent four-sided subdomain is merged with this three-sided subdomain", and
// 4.2.2: a short MA branch, of length below R times the largest radius on it, is merged with its
// neighbour). Merging two consecutive pieces of a region drops the rib between them: the merged piece
// faces a far side of several edges, which the mesh maps onto the element just as one (every point of a
// Voronoi region projects onto its element inside the region, so the strips stay inside it).
#include "piece.hpp"

#include "element_param.hpp"

#include <algorithm>

namespace matmesh::detail {

namespace {

struct Measure {
  double width = 0.0;   // along the element (at a reflex vertex: across the far side)
  double height = 0.0;  // the longer rib
  double far = 0.0;     // the far side's length (chords of its edges)
  double scale = 0.0;   // the largest radius on the far side
  bool three_sided = false;
};

Measure measure(const Decomposition& d, const MatElement& el, const Piece& p) {
  Measure m;
  auto at = [&](int v) { return d.vertices[v].position; };
  const bool reflex = el.kind == MatElement::Kind::ReflexVertex;
  m.width = reflex ? distance(at(p.top_a), at(p.top_b)) : elementLength(el, p.a.u, p.b.u);
  m.height = std::max(distance(at(p.top_a), at(p.a.vertex)), distance(at(p.top_b), at(p.b.vertex)));
  m.scale = std::max(d.vertices[p.top_a].r, d.vertices[p.top_b].r);
  for (int f : p.far) {
    const DecompositionEdge& e = d.edges[f >= 0 ? f : ~f];
    m.far += distance(at(e.v0), at(e.v1));
    m.scale = std::max({m.scale, d.vertices[e.v0].r, d.vertices[e.v1].r});
  }
  m.three_sided = reflex || p.far.empty() || p.top_a == p.a.vertex || p.top_b == p.b.vertex;
  return m;
}

// Whether pieces i and i + 1 share a rib (the second follows the first along the region's boundary).
bool adjacent(const std::vector<Piece>& p, size_t i) {
  return i + 1 < p.size() && p[i].a.vertex == p[i + 1].b.vertex && p[i].top_a == p[i + 1].top_b;
}

}  // namespace

void mergeNarrowPieces(const MedialAxis& axis, const Decomposition& d, int element,
                       const DecomposeParams& params, std::vector<Piece>& pieces, RuleCounts& counts) {
  const MatElement& el = axis.elements[element];
  // Each merge removes a piece, so this ends; a piece left narrow has no neighbour to merge with.
  for (size_t i = 0; i < pieces.size();) {
    const Measure m = measure(d, el, pieces[i]);
    const bool narrow = m.height > params.max_aspect * m.width;
    const bool narrow_triangle = m.three_sided && narrow;
    const bool short_branch = !m.three_sided && (narrow || m.far < params.short_branch * m.scale);
    const bool left = i > 0 && adjacent(pieces, i - 1), right = adjacent(pieces, i);
    if (!(narrow_triangle || short_branch) || !(left || right)) {
      ++i;
      continue;
    }
    // Into the wider neighbour.
    bool into_right = right;
    if (left && right)
      into_right = measure(d, el, pieces[i + 1]).width > measure(d, el, pieces[i - 1]).width;
    const size_t first = into_right ? i : i - 1;
    Piece& p = pieces[first];
    const Piece& q = pieces[first + 1];
    p.a = q.a;
    p.top_a = q.top_a;
    p.far.insert(p.far.end(), q.far.begin(), q.far.end());
    if (p.branch < 0) p.branch = q.branch;
    p.rules |= q.rules | static_cast<unsigned>(narrow_triangle ? Rule::MergedNarrowTriangle : Rule::MergedShortBranch);
    (narrow_triangle ? counts.merged_narrow_triangles : counts.merged_short_branches)++;
    pieces.erase(pieces.begin() + static_cast<long>(first) + 1);
    i = first;  // the merged piece may still be narrow
  }
}

}  // namespace matmesh::detail
