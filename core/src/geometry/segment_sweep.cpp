// The sweeps of segment_sweep.hpp: Shamos–Hoey for whether segments meet, and the same sweep answering,
// for the leftmost vertex of each polygon and for each query point, which edge lies directly below it.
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

namespace {

// A probe point for the status of the sweep: segment i is below it where it lies to the left of the
// segment (which runs from its first end point in sweep order), above it where to the right.
struct Probe {
  Vec2 p;
};

struct BelowOrProbe : Below {
  using is_transparent = void;
  using Below::operator();
  bool operator()(int i, const Probe& q) const {
    const Segment& s = (*segments)[i];
    return orient(s.first, s.second, q.p) > 0;
  }
  bool operator()(const Probe& q, int i) const {
    const Segment& s = (*segments)[i];
    return orient(s.first, s.second, q.p) < 0;
  }
};

}  // namespace

// The edge directly below a point p, from polygon L, has L's interior above it or not: p is inside L
// and, as no other polygon separates them, L is the innermost around p; or p is outside L and in the
// face L lies in, whose innermost polygon is L's parent. A polygon's parent is asked at its first
// vertex in sweep order, before its own edges enter; its edges' polygons started before it, their
// parents known by then. At one point edges ending leave, then the questions are asked, then the
// edges starting enter.
bool nestPolygons(const std::vector<std::vector<Vec2>>& polygons, const std::vector<Vec2>& points,
                  std::vector<int>& parent, std::vector<int>& inside) {
  std::vector<Segment> segments;
  std::vector<int> polygon_of;
  std::vector<char> interior_above;
  struct Event {
    Vec2 p;
    int order;  // 0 leave, 1 ask, 2 enter
    int id;     // segment; polygon (ask, id < polygons) or point (ask, id - polygons)
  };
  std::vector<Event> events;
  const int np = static_cast<int>(polygons.size());
  for (int k = 0; k < np; ++k) {
    const auto& poly = polygons[k];
    const size_t n = poly.size();
    if (n < 2) continue;
    double area = 0;
    for (size_t i = 0; i < n; ++i) area += cross(poly[i] - poly[0], poly[(i + 1) % n] - poly[0]);
    size_t first = 0;
    for (size_t i = 1; i < n; ++i) {
      if (before(poly[i], poly[first])) first = i;
    }
    events.push_back({poly[first], 1, k});
    for (size_t i = 0; i < n; ++i) {
      const Vec2 a = poly[i], b = poly[(i + 1) % n];
      if (a == b) continue;
      const bool forward = before(a, b);
      // Walking a to b the interior is on the left (counter-clockwise) or the right: above a segment
      // running in sweep order, below one running against it.
      interior_above.push_back(forward == (area > 0));
      segments.push_back(forward ? Segment{a, b} : Segment{b, a});
      polygon_of.push_back(k);
      const int id = static_cast<int>(segments.size()) - 1;
      events.push_back({segments[id].first, 2, id});
      events.push_back({segments[id].second, 0, id});
    }
  }
  for (size_t i = 0; i < points.size(); ++i) events.push_back({points[i], 1, np + static_cast<int>(i)});
  std::sort(events.begin(), events.end(), [](const Event& e, const Event& f) {
    if (e.p != f.p) return before(e.p, f.p);
    return e.order < f.order;
  });
  parent.assign(polygons.size(), -1);
  inside.assign(points.size(), -1);
  bool met = false;
  std::set<int, BelowOrProbe> status(BelowOrProbe{{&segments, &met}});
  std::vector<std::set<int, BelowOrProbe>::iterator> where(segments.size());
  for (const Event& e : events) {
    if (e.order == 1) {
      auto it = status.lower_bound(Probe{e.p});
      int face = -1;
      if (it != status.begin()) {
        const int below = *std::prev(it);
        const int l = polygon_of[below];
        face = interior_above[below] ? l : parent[l];
      }
      (e.id < np ? parent[e.id] : inside[e.id - np]) = face;
    } else if (e.order == 2) {
      const auto it = status.insert(e.id).first;
      where[e.id] = it;
      if (met) return false;
      if (it != status.begin() && meet(segments[*std::prev(it)], segments[e.id])) return false;
      if (std::next(it) != status.end() && meet(segments[e.id], segments[*std::next(it)])) return false;
    } else {
      const auto next = status.erase(where[e.id]);
      if (next != status.begin() && next != status.end() && meet(segments[*std::prev(next)], segments[*next]))
        return false;
    }
  }
  return true;
}

}  // namespace matmesh
