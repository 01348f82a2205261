// Draft loops, their conversion to and from core shapes, and their validation (draft.hpp).
#include "scene/draft.hpp"

#include <algorithm>
#include <cmath>

namespace matmesh::viewer {
namespace {

// The draft edge whose end points are the element's (either way round): validation of assembled
// regions names elements of normalised loops, whose order and direction may differ from the draft's.
void locate(const Draft& d, const Element& e, int& loop, int& edge) {
  const Vec2 a = startPoint(e), b = endPoint(e);
  for (size_t l = 0; l < d.loops.size(); ++l) {
    const DraftLoop& dl = d.loops[l];
    for (size_t i = 0; i < dl.edgeCount(); ++i) {
      const Vec2 p = dl.points[i], q = dl.points[(i + 1) % dl.points.size()];
      if ((p == a && q == b) || (p == b && q == a)) {
        loop = int(l);
        edge = int(i);
        return;
      }
    }
  }
}

const Loop& loopOf(const Shape& s, int index) { return index == 0 ? s.outer : s.holes[size_t(index - 1)]; }

}  // namespace

size_t DraftLoop::edgeCount() const {
  if (points.size() < 2) return 0;
  return closed ? points.size() : points.size() - 1;
}

Element DraftLoop::edge(size_t i) const {
  const Vec2 a = points[i], b = points[(i + 1) % points.size()];
  if (bulges[i] == 0.0 || a == b) return Line{a, b};
  return Arc::fromBulge(a, b, bulges[i]);
}

Vec2 DraftLoop::edgeMiddle(size_t i) const {
  const Vec2 a = points[i], b = points[(i + 1) % points.size()];
  const Vec2 d = b - a;
  // The arc's midpoint lies on the chord's perpendicular bisector at sagitta s = bulge·|d|/2, on the
  // chord's right for a positive (counter-clockwise) bulge.
  return 0.5 * (a + b) - perpLeft(d) * (0.5 * bulges[i]);
}

double bulgeThrough(Vec2 a, Vec2 b, Vec2 middle) {
  const Vec2 d = b - a;
  const double c = norm(d);
  if (c == 0.0) return 0.0;
  const double s_right = -cross(d, middle - a) / c;
  return std::clamp(2.0 * s_right / c, -kMaxBulge, kMaxBulge);
}

Draft draftFromRegions(const std::vector<Shape>& regions) {
  Draft d;
  auto add = [&](const Loop& loop) {
    DraftLoop dl;
    dl.closed = true;
    for (const Element& e : loop.elements) {
      if (const Arc* a = std::get_if<Arc>(&e)) {
        const int halves = a->isFullCircle() ? 2 : 1;
        for (int h = 0; h < halves; ++h) {
          dl.points.push_back(a->at(double(h) / halves));
          dl.bulges.push_back(std::tan(a->sweep() / halves / 4.0));
        }
      } else {
        dl.points.push_back(startPoint(e));
        dl.bulges.push_back(0.0);
      }
    }
    d.loops.push_back(std::move(dl));
  };
  for (const Shape& s : regions) {
    add(s.outer);
    for (const Loop& h : s.holes) add(h);
  }
  return d;
}

DraftCheck checkDraft(const Draft& draft, const Tolerances& tol) {
  DraftCheck out;
  std::vector<Loop> loops;
  std::vector<int> draft_index;
  Box box;
  for (size_t l = 0; l < draft.loops.size(); ++l) {
    const DraftLoop& dl = draft.loops[l];
    if (!dl.closed) {
      if (!dl.points.empty())
        out.note =
            "loop " + std::to_string(l + 1) + " is open: click its first vertex or press Enter to close it";
      continue;
    }
    Loop loop;
    for (size_t i = 0; i < dl.edgeCount(); ++i) {
      loop.elements.push_back(dl.edge(i));
      box.add(boundingBox(loop.elements.back()));
    }
    loops.push_back(std::move(loop));
    draft_index.push_back(int(l));
  }
  if (loops.empty()) {
    if (out.note.empty()) out.note = "no closed loop yet: click to add vertices";
    return out;
  }
  const std::vector<Issue> loose = validateLoops(loops, box.diagonal(), tol);
  if (!loose.empty()) {
    const Issue& first = loose.front();
    out.problem = first.message();
    if (first.loop >= 0 && first.loop < int(draft_index.size())) {
      out.loop = draft_index[size_t(first.loop)];
      out.edge = first.element;
    }
    return out;
  }
  std::vector<Shape> regions = assembleRegions(std::move(loops));
  for (size_t r = 0; r < regions.size(); ++r) {
    const std::vector<Issue> issues = validate(regions[r], tol);
    if (!issues.empty()) {
      const Issue& first = issues.front();
      out.problem = (regions.size() > 1 ? "region " + std::to_string(r + 1) + ": " : "") + first.message();
      const Shape& s = regions[r];
      if (first.loop >= 0 && first.loop <= int(s.holes.size())) {
        const Loop& l = loopOf(s, first.loop);
        if (first.element >= 0 && first.element < int(l.elements.size()))
          locate(draft, l.elements[size_t(first.element)], out.loop, out.edge);
      }
      return out;
    }
  }
  for (Shape& s : regions) s = normalize(std::move(s));
  out.regions = std::move(regions);
  return out;
}

}  // namespace matmesh::viewer
