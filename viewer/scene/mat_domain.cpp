// Domains, events and lookups of the medial axis (mat_domain.hpp).
#include "scene/mat_domain.hpp"

#include <algorithm>

namespace matmesh::viewer {

std::vector<OffsetEvent> offsetEvents(const std::vector<MatDomain>& domains) {
  std::vector<OffsetEvent> events;
  for (size_t d = 0; d < domains.size(); ++d) {
    const MedialAxis& m = domains[d].axis;
    if (!m.error.empty()) continue;
    for (size_t s = 0; s < m.stages.size(); ++s) events.push_back({int(d), int(s), m.stages[s].h});
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const OffsetEvent& a, const OffsetEvent& b) { return a.h < b.h; });
  return events;
}

double largestRadius(const std::vector<MatDomain>& domains) {
  double r = 0.0;
  for (const MatDomain& d : domains)
    if (d.axis.error.empty())
      for (const BranchPoint& p : d.axis.branch_points) r = std::max(r, p.h);
  return r;
}

double adjacentEventH(const std::vector<OffsetEvent>& events, double h, bool forward, double largest) {
  const double eps = 1e-9 * largest;
  if (forward) {
    for (const OffsetEvent& e : events)
      if (e.h > h + eps) return e.h;
  } else {
    for (auto it = events.rbegin(); it != events.rend(); ++it)
      if (it->h < h - eps) return it->h;
  }
  return h;
}

const MedialAxis* findAxis(const std::vector<MatDomain>& domains, const PickId& id) {
  if (id.region < 0 || id.region >= int(domains.size())) return nullptr;
  const MedialAxis& m = domains[size_t(id.region)].axis;
  return m.error.empty() ? &m : nullptr;
}

namespace {

template <typename T>
const T* item(const std::vector<T>& items, int index) {
  return index >= 0 && index < int(items.size()) ? &items[size_t(index)] : nullptr;
}

}  // namespace

const MaBranch* findBranch(const std::vector<MatDomain>& domains, const PickId& id) {
  const MedialAxis* m = findAxis(domains, id);
  return m && id.kind == PickId::Kind::Branch ? item(m->branches, id.index) : nullptr;
}

const BranchPoint* findBranchPoint(const std::vector<MatDomain>& domains, const PickId& id) {
  const MedialAxis* m = findAxis(domains, id);
  return m && id.kind == PickId::Kind::BranchPoint ? item(m->branch_points, id.index) : nullptr;
}

const VoronoiRegion* findVoronoiRegion(const std::vector<MatDomain>& domains, const PickId& id) {
  const MedialAxis* m = findAxis(domains, id);
  return m && id.kind == PickId::Kind::VoronoiRegion ? item(m->regions, id.index) : nullptr;
}

const Subdomain* findSubdomain(const std::vector<MatDomain>& domains, const PickId& id) {
  const MedialAxis* m = findAxis(domains, id);
  return m && id.kind == PickId::Kind::Subdomain
             ? item(domains[size_t(id.region)].decomposition.subdomains, id.index)
             : nullptr;
}

Element elementGeometry(const MatElement& e) {
  if (e.kind == MatElement::Kind::Arc) return Arc{e.center, e.radius, e.start, e.end, e.ccw};
  return Line{e.start, e.end};
}

}  // namespace matmesh::viewer
