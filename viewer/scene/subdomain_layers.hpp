// Layers of the `subdomains` stage: the decomposition of every region into three- and four-sided
// subdomains (Gursoy & Patrikalakis 4.2.1), filled by their number of sides or by their length scale
// (the radius function's largest value on them, which sets the mesh's spacing), with their edges, the
// ribs from each branch point down to its projections on the boundary elements, those projections
// (feet) as markers, and the outline of every subdomain a processing rule of 4.2.2 changed, in the
// rule's colour (ruleColor). The edges are the core's decomposition edges sampled through edgePoint.
#pragma once

#include <vector>

#include "scene/mat_domain.hpp"

namespace matmesh::viewer {

namespace layer {
inline constexpr const char* kSubdomains = "Subdomains";
inline constexpr const char* kSubdomainEdges = "Subdomain edges";
inline constexpr const char* kRibs = "Ribs";
inline constexpr const char* kProjections = "Branch point projections";
inline constexpr const char* kRuleMarks = "Rule changes";
}  // namespace layer

/// What colours a subdomain's fill.
enum class SubdomainColoring { Sides, LengthScale };

/// The largest length scale of any subdomain of the domains (0 for none): the colour bar's right end.
double largestLengthScale(const std::vector<MatDomain>& domains);

/// The boundary of subdomain `s` of `d` as a closed polygon, counter-clockwise (subdomainEdges' order),
/// its curved edges sampled within `tolerance` (absolute, world units).
std::vector<Vec2> subdomainRing(const MedialAxis& axis, const Decomposition& d, const Subdomain& s,
                                double tolerance);

/// Rebuilds the subdomain layers from every domain whose decomposition has no error; `tolerance` is the
/// display tolerance (world units).
void buildSubdomainLayers(Scene& scene, const std::vector<MatDomain>& domains, SubdomainColoring coloring,
                          double tolerance);

}  // namespace matmesh::viewer
