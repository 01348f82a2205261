// The medial axis as the viewer holds it: one domain per region of the document, the pipeline's results
// for it (pipeline.hpp: the shape the MAT saw, curves approximated by lines and arcs, paper 3.2, and its
// MedialAxis), and the offset stages of all domains merged into one list of events (eq. 8: the
// effective offset distances H).
#pragma once

#include <matmesh/mat.hpp>
#include <matmesh/pipeline.hpp>
#include <vector>

#include "scene/scene.hpp"

namespace matmesh::viewer {

/// One region's results: `shape` (normalised, curves approximated: the axis's elements refer to its
/// loops) and `axis` are what the axis stages draw.
using MatDomain = pipeline::Region;

/// An offset stage of one domain.
struct OffsetEvent {
  int domain = -1;
  int stage = -1;  // index into the domain's axis.stages
  double h = 0.0;
};

/// The stages of every domain without an error, by ascending h (ties by domain).
std::vector<OffsetEvent> offsetEvents(const std::vector<MatDomain>& domains);

/// The largest radius of every axis (the offset distance at which everything is burnt), 0 for none.
double largestRadius(const std::vector<MatDomain>& domains);

/// The h of the first event above (`forward`) or below `h` by more than a relative 1e-9 of the largest
/// radius; `h` itself when there is none.
double adjacentEventH(const std::vector<OffsetEvent>& events, double h, bool forward, double largest);

/// The medial axis items a pick id names, or nullptr when it names none of `domains`.
const MedialAxis* findAxis(const std::vector<MatDomain>& domains, const PickId& id);
const MaBranch* findBranch(const std::vector<MatDomain>& domains, const PickId& id);
const BranchPoint* findBranchPoint(const std::vector<MatDomain>& domains, const PickId& id);
const VoronoiRegion* findVoronoiRegion(const std::vector<MatDomain>& domains, const PickId& id);
const Subdomain* findSubdomain(const std::vector<MatDomain>& domains, const PickId& id);

/// A MAT element as a boundary element to draw: a line or an arc (a reflex vertex has no extent and
/// gives a line of zero length at its point).
Element elementGeometry(const MatElement& e);

}  // namespace matmesh::viewer
