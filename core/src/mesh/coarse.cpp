// The coarse mesh (Gursoy & Patrikalakis 1992, 4.2.1: "Such a coarse discretization can be effectively
// used as a FE mesh in a p-version FEA"): every subdomain as one second-order element, its corners the
// decomposition's vertices and its mid-side nodes the middle of each side on the side itself (on the arc,
// on the conic branch), shared with the neighbour across the side.
#include <map>
#include <matmesh/mesh.hpp>

namespace matmesh {

CoarseMesh coarseMesh(const MedialAxis& axis, const Decomposition& d) {
  CoarseMesh m;
  if (!d.error.empty()) {
    m.error = "decomposition has an error: " + d.error;
    return m;
  }
  std::vector<int> vertex_node(d.vertices.size(), -1), mid_node(d.edges.size(), -1);
  auto vertex = [&](int v) {
    if (vertex_node[v] < 0) {
      vertex_node[v] = static_cast<int>(m.nodes.size());
      m.nodes.push_back(d.vertices[v].position);
    }
    return vertex_node[v];
  };
  auto middle = [&](int e) {
    if (mid_node[e] < 0) {
      mid_node[e] = static_cast<int>(m.nodes.size());
      m.nodes.push_back(edgePoint(axis, d, d.edges[e], 0.5));
    }
    return mid_node[e];
  };
  for (int s = 0; s < static_cast<int>(d.subdomains.size()); ++s) {
    const Subdomain& sd = d.subdomains[s];
    // A second-order side is one edge, so a subdomain whose far side a rule made of several edges is
    // reported rather than written wrongly.
    const std::vector<std::pair<int, bool>> sides = subdomainEdges(sd);
    if (sides.size() != 3 && sides.size() != 4) {
      m = CoarseMesh{};
      m.error = "subdomain " + std::to_string(s) + " has " + std::to_string(sides.size()) +
                " sides: no second-order element";
      return m;
    }
    std::vector<int> cell;
    for (const auto& [e, forward] : sides) cell.push_back(vertex(forward ? d.edges[e].v0 : d.edges[e].v1));
    for (const auto& [e, forward] : sides) cell.push_back(middle(e));
    m.cells.push_back(std::move(cell));
    m.cell_subdomain.push_back(s);
    m.cell_element.push_back(sd.element);
    for (int b : sd.boundary) {
      const DecompositionEdge& e = d.edges[b];
      const MatElement& el = axis.elements[e.element];
      m.boundary.push_back({vertex(e.v0), vertex(e.v1), middle(b)});
      m.boundary_tags.push_back({vertex(e.v0), vertex(e.v1), el.loop, el.element});
    }
  }
  return m;
}

}  // namespace matmesh
