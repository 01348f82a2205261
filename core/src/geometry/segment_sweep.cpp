#include "segment_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>

namespace matmesh {
namespace {

using Segment = std::pair<Vec2, Vec2>;

// a + b = s + e exactly (Knuth's branch-free TwoSum).
void twoSum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a, av = s - bv;
  e = (a - av) + (b - bv);
}

// Sign of the turn a→b→c, exact (barring underflow): +1 left, -1 right, 0 collinear.
int exactOrient(Vec2 a, Vec2 b, Vec2 c) {
  const double l = (b.x - a.x) * (c.y - a.y), r = (b.y - a.y) * (c.x - a.x);
  const double det = l - r;
  // Shewchuk's static filter bound for orient2d, as in orient (geometry.cpp).
  const double bound = 3.3306690738754716e-16 * (std::abs(l) + std::abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  // A zero difference in each product (a repeated point, an axis-parallel pair): exactly collinear.
  if ((b.x == a.x || c.y == a.y) && (b.y == a.y || c.x == a.x)) return 0;
  // Exactly: each difference is the sum of two doubles, each product of parts the sum of two (fma);
  // the 16 terms are summed into a nonoverlapping expansion (Shewchuk's Grow-Expansion), whose largest
  // nonzero component has the sign of the sum.
  double bx[2], cy[2], by[2], cx[2];
  twoSum(b.x, -a.x, bx[0], bx[1]);
  twoSum(c.y, -a.y, cy[0], cy[1]);
  twoSum(b.y, -a.y, by[0], by[1]);
  twoSum(c.x, -a.x, cx[0], cx[1]);
  double h[16];
  int m = 0;
  auto grow = [&](double q) {
    for (int k = 0; k < m; ++k) twoSum(q, h[k], q, h[k]);
    h[m++] = q;
  };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double p = bx[i] * cy[j], q = by[i] * cx[j];
      grow(p), grow(std::fma(bx[i], cy[j], -p));
      grow(-q), grow(-std::fma(by[i], cx[j], -q));
    }
  while (m > 0 && h[m - 1] == 0) --m;
  return m == 0 ? 0 : (h[m - 1] > 0 ? 1 : -1);
}

// The sweep order: by x, then by y (a sweep line turned by an infinitesimal angle, so that a vertical
// segment is swept from its lower end to its upper one).
bool before(Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); }

// Whether two segments (each from its first end point in sweep order) meet anywhere but at an end
// point they share.
bool meet(const Segment& s, const Segment& t) {
  const int o1 = exactOrient(t.first, t.second, s.first), o2 = exactOrient(t.first, t.second, s.second);
  const int o3 = exactOrient(s.first, s.second, t.first), o4 = exactOrient(s.first, s.second, t.second);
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
    int side = exactOrient(other.first, other.second, later.first);
    if (side == 0 && later.first == other.first) side = exactOrient(other.first, other.second, later.second);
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
