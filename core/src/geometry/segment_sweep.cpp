#include "segment_sweep.hpp"

#include <algorithm>
#include <iterator>
#include <set>

namespace matmesh {
namespace {

using Segment = std::pair<Vec2, Vec2>;

// The sweep order: by x, then by y (a sweep line turned by an infinitesimal angle, so that a vertical
// segment is swept from its lower end to its upper one).
bool before(Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); }

// Whether two segments (each from its first end point in sweep order) meet anywhere but at an end
// point they share.
bool meet(const Segment& s, const Segment& t) {
  const int o1 = orient(t.first, t.second, s.first), o2 = orient(t.first, t.second, s.second);
  const int o3 = orient(s.first, s.second, t.first), o4 = orient(s.first, s.second, t.second);
  if (o1 * o2 > 0 || o3 * o4 > 0) return false;
  if (o1 == 0 && o2 == 0) {
    // Collinear: they overlap unless one ends at or before where the other starts.
    const Vec2 lo = before(s.first, t.first) ? t.first : s.first;
    const Vec2 hi = before(s.second, t.second) ? s.second : t.second;
    return before(lo, hi);
  }
  // Not collinear, they meet at one point: a shared end point or not.
  return s.first != t.first && s.first != t.second && s.second != t.first && s.second != t.second;
}

// The order of the sweep's status, bottom to top where the later starting of two segments starts.
// Starting on the other segment, or where it starts and in its direction, is meeting it: `met` is set
// and the sweep ends.
struct Below {
  const std::vector<Segment>* segments;
  bool* met;
  bool operator()(int i, int j) const {
    const bool i_later = !before((*segments)[i].first, (*segments)[j].first);
    const Segment& later = (*segments)[i_later ? i : j];
    const Segment& other = (*segments)[i_later ? j : i];
    int side = orient(other.first, other.second, later.first);
    if (side == 0 && later.first == other.first) side = orient(other.first, other.second, later.second);
    if (side == 0) {
      *met = true;
      return i < j;
    }
    return i_later ? side < 0 : side > 0;
  }
};

}  // namespace

// Shamos–Hoey: the segments crossed by the sweep line, in order, only change at end points; the first
// meeting in sweep order is found when its two segments are neighbours in that order, which they are
// by then. At each end point, the segments ending there leave before those starting there enter, so
// that segments meeting only at a shared end point are never compared there.
bool segmentsMeet(const std::vector<Segment>& input) {
  std::vector<Segment> segments;
  segments.reserve(input.size());
  for (const auto& [a, b] : input) segments.push_back(before(a, b) ? Segment{a, b} : Segment{b, a});
  struct Event {
    Vec2 p;
    bool enter;
    int id;
  };
  std::vector<Event> events;
  events.reserve(2 * segments.size());
  for (size_t k = 0; k < segments.size(); ++k) {
    events.push_back({segments[k].first, true, static_cast<int>(k)});
    events.push_back({segments[k].second, false, static_cast<int>(k)});
  }
  std::sort(events.begin(), events.end(), [](const Event& e, const Event& f) {
    return before(e.p, f.p) || (e.p == f.p && !e.enter && f.enter);
  });
  bool met = false;
  std::set<int, Below> status(Below{&segments, &met});
  std::vector<std::set<int, Below>::iterator> where(segments.size());
  for (const Event& e : events) {
    if (e.enter) {
      const auto it = status.insert(e.id).first;
      where[e.id] = it;
      if (met) return true;
      if (it != status.begin() && meet(segments[*std::prev(it)], segments[e.id])) return true;
      if (std::next(it) != status.end() && meet(segments[e.id], segments[*std::next(it)])) return true;
    } else {
      const auto next = status.erase(where[e.id]);
      if (next != status.begin() && next != status.end() && meet(segments[*std::prev(next)], segments[*next]))
        return true;
    }
  }
  return false;
}

}  // namespace matmesh
