// Loops and shapes (shape.hpp): area, bounds, orientation, point containment, and sorting loose loops
// into regions with holes.
#include <matmesh/shape.hpp>

#include "../geometry/box_grid.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>

namespace matmesh {
namespace {

double chordAngle(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 u = a - p, v = b - p;
  return std::atan2(cross(u, v), dot(u, v));
}

// Angle subtended at p by the arc of circle (c, r) from angle a0 sweeping `sweep`, whose end points
// are s and e: the chord's angle, plus a full turn when p lies in the circular segment between chord
// and arc. A p on the chord itself (the chord's angle is then ±π, either sign) splits the arc in two.
double arcAngle(Vec2 c, double r, Vec2 s, Vec2 e, double a0, double sweep, Vec2 p, int depth) {
  const double half = a0 + sweep / 2;
  const Vec2 mid = c + r * Vec2{std::cos(half), std::sin(half)};
  const int side = orient(s, e, p);
  const bool on_chord = side == 0 && dot(s - p, e - p) <= 0;
  if ((s == e || on_chord) && depth < 8)
    return arcAngle(c, r, s, mid, a0, sweep / 2, p, depth + 1) + arcAngle(c, r, mid, e, half, sweep / 2, p, depth + 1);
  double angle = chordAngle(p, s, e);
  if (distance(p, c) < r && side != 0 && side == orient(s, e, mid)) angle += sweep > 0 ? 2 * kPi : -2 * kPi;
  return angle;
}

// Angle subtended at p by the element, signed (counter-clockwise positive).
double subtendedAngle(const Element& e, Vec2 p) {
  auto chord = [p](Vec2 a, Vec2 b) { return chordAngle(p, a, b); };
  if (const auto* a = std::get_if<Arc>(&e)) return arcAngle(a->center, a->radius, a->start, a->end, a->startAngle(), a->sweep(), p, 0);
  if (const auto* c = std::get_if<Nurbs>(&e)) {
    double angle = 0;
    const auto br = c->spanBreaks();
    Vec2 prev = c->at(c->t0());
    for (size_t s = 0; s + 1 < br.size(); ++s)
      for (int k = 1; k <= 64; ++k) {
        const Vec2 q = c->at(br[s] + (br[s + 1] - br[s]) * k / 64.0);
        angle += chord(prev, q);
        prev = q;
      }
    return angle;
  }
  const auto& l = std::get<Line>(e);
  return chord(l.a, l.b);
}

// An arc's end point counts as on its circle within a few rounding errors of the coordinates.
bool onCircle(const Arc& a, Vec2 p) {
  const double scale = std::max({std::abs(a.center.x), std::abs(a.center.y), a.radius});
  return std::abs(distance(p, a.center) - a.radius) <= 16 * std::numeric_limits<double>::epsilon() * scale;
}

// Moves one end of an arc to p. Off the circle, the centre moves to the nearest point of the new
// chord's perpendicular bisector, so that both ends lie on the refitted circle; the sense stays.
void moveArcEnd(Arc& a, Vec2 p, bool at_start) {
  if (a.isFullCircle()) a.start = a.end = p;
  else (at_start ? a.start : a.end) = p;
  if (onCircle(a, p)) return;
  if (a.isFullCircle()) {
    a.radius = distance(a.center, p);
    return;
  }
  const Vec2 mid = 0.5 * (a.start + a.end), n = perpLeft(a.end - a.start);
  a.center = mid + n * (dot(a.center - mid, n) / dot(n, n));
  a.radius = distance(a.center, a.start);
}

// Where the circles of two arcs meet nearest the middle of p and q, when that is within `reach` of both.
std::optional<Vec2> circlesMeet(const Arc& a, const Arc& b, Vec2 p, Vec2 q, double reach) {
  const Vec2 d = b.center - a.center;
  const double D = norm(d);
  if (!(D > 0)) return std::nullopt;
  const Vec2 u = d / D;
  const double x = 0.5 * (D + (a.radius - b.radius) * (a.radius + b.radius) / D);
  const double h2 = (a.radius - x) * (a.radius + x);
  if (!(h2 >= 0)) return std::nullopt;
  const Vec2 m = a.center + x * u, off = std::sqrt(h2) * perpLeft(u), mid = 0.5 * (p + q);
  const Vec2 best = distance(m + off, mid) <= distance(m - off, mid) ? m + off : m - off;
  if (distance(best, p) <= reach && distance(best, q) <= reach) return best;
  return std::nullopt;
}

void moveEnd(Element& e, Vec2 p, bool at_start) {
  if ((at_start ? startPoint(e) : endPoint(e)) == p) return;
  if (auto* a = std::get_if<Arc>(&e)) moveArcEnd(*a, p, at_start);
  else if (at_start) setStartPoint(e, p);
  else setEndPoint(e, p);
}

}  // namespace

void joinEnds(Element& prev, Element& next, double reach) {
  const Vec2 p = endPoint(prev), q = startPoint(next);
  if (p == q) return;
  const auto* ap = std::get_if<Arc>(&prev);
  const auto* an = std::get_if<Arc>(&next);
  if (&prev == &next) {  // a loop of one element: an arc becomes the full circle
    moveEnd(prev, q, false);
    return;
  }
  // The joint stays where the more constrained element ends: an arc, then a curve (moving its end
  // means clamping it and changing a control point), then a line.
  Vec2 joint = q;
  if (ap && an) {
    // Where the circles meet (tangent arcs joined across a dropped line meet there at a slight convex
    // angle); for circles that (nearly) coincide, an end already on both.
    if (const auto meet = circlesMeet(*ap, *an, p, q, reach)) joint = *meet;
    else if (onCircle(*an, p)) joint = p;
    else if (!onCircle(*ap, q)) joint = 0.5 * (p + q);
  } else if (ap || (!an && kindOf(prev) == ElementKind::Curve && kindOf(next) == ElementKind::Line)) {
    joint = p;
  }
  moveEnd(prev, joint, false);
  moveEnd(next, joint, true);
}

double Loop::signedArea() const {
  if (elements.empty()) return 0;
  const Vec2 o = startPoint(elements.front());
  double a = 0;
  for (const auto& e : elements) a += areaContribution(e, o);
  return a;
}

Box Loop::boundingBox() const {
  Box b;
  for (const auto& e : elements) b.add(matmesh::boundingBox(e));
  return b;
}

double Loop::perimeter() const {
  double p = 0;
  for (const auto& e : elements) p += length(e);
  return p;
}

Loop Loop::reversed() const {
  Loop r;
  r.elements.reserve(elements.size());
  for (auto it = elements.rbegin(); it != elements.rend(); ++it) r.elements.push_back(matmesh::reversed(*it));
  return r;
}

double Loop::maxGap() const {
  double g = 0;
  for (size_t i = 0; i < elements.size(); ++i)
    g = std::max(g, distance(endPoint(elements[i]), startPoint(elements[(i + 1) % elements.size()])));
  return g;
}

double Shape::area() const {
  double a = std::abs(outer.signedArea());
  for (const auto& h : holes) a -= std::abs(h.signedArea());
  return a;
}

Box Shape::boundingBox() const { return outer.boundingBox(); }

double Shape::perimeter() const {
  double p = outer.perimeter();
  for (const auto& h : holes) p += h.perimeter();
  return p;
}

int windingNumber(const Loop& loop, Vec2 p) {
  double total = 0;
  for (const auto& e : loop.elements) total += subtendedAngle(e, p);
  return static_cast<int>(std::lround(total / (2 * kPi)));
}

bool Shape::contains(Vec2 p) const {
  const double eps = 1e-12 * std::max(1.0, boundingBox().diagonal());
  auto onBoundary = [&](const Loop& l) {
    return std::any_of(l.elements.begin(), l.elements.end(), [&](const Element& e) { return distanceTo(e, p) <= eps; });
  };
  if (!boundingBox().overlaps(Box{p, p}, eps)) return false;
  if (onBoundary(outer)) return true;
  if (windingNumber(outer, p) == 0) return false;
  for (const auto& h : holes) {
    if (onBoundary(h)) return true;
    if (h.boundingBox().overlaps(Box{p, p}) && windingNumber(h, p) != 0) return false;
  }
  return true;
}

bool normalizeReverses(const Loop& loop, bool hole) {
  return hole ? loop.signedArea() > 0 : loop.signedArea() < 0;
}

Shape normalize(Shape s) {
  if (normalizeReverses(s.outer, false)) s.outer = s.outer.reversed();
  for (auto& h : s.holes)
    if (normalizeReverses(h, true)) h = h.reversed();
  return s;
}

std::vector<Shape> assembleRegions(std::vector<Loop> loops, FillRule rule) {
  const size_t n = loops.size();
  std::vector<double> area(n);
  std::vector<Box> box(n);
  for (size_t i = 0; i < n; ++i) area[i] = loops[i].signedArea(), box[i] = loops[i].boundingBox();

  // containers[i]: loops that enclose loop i, found with a box prefilter and one winding test each
  // (the loops do not cross, so any point of loop i decides).
  std::vector<std::vector<size_t>> containers(n);
  Box all;
  for (const Box& b : box) all.add(b);
  BoxGrid grid(all, n);
  for (size_t i = 0; i < n; ++i) grid.insert(static_cast<int>(i), box[i]);
  grid.finish();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 probe = startPoint(loops[i].elements.front());
    grid.query(box[i], [&](int jj) {
      const size_t j = static_cast<size_t>(jj);
      const Box& bj = box[j];
      if (j == i || std::abs(area[j]) <= std::abs(area[i])) return true;
      if (bj.min.x > box[i].min.x || bj.min.y > box[i].min.y || bj.max.x < box[i].max.x || bj.max.y < box[i].max.y)
        return true;
      if (windingNumber(loops[j], probe) != 0) containers[i].push_back(j);
      return true;
    });
  }
  // Role of each loop: +1 outer boundary of material, -1 hole boundary, 0 not a boundary.
  std::vector<int> role(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (rule == FillRule::EvenOdd) {
      role[i] = containers[i].size() % 2 == 0 ? 1 : -1;
    } else {
      int outside = 0;
      for (size_t j : containers[i]) outside += area[j] > 0 ? 1 : -1;
      const int inside = outside + (area[i] > 0 ? 1 : -1);
      role[i] = (outside == 0 && inside != 0) ? 1 : (outside != 0 && inside == 0) ? -1 : 0;
    }
  }
  // Each hole belongs to its innermost enclosing outer loop.
  std::vector<Shape> regions;
  std::vector<long> region_of(n, -1);
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (box[a].min.x != box[b].min.x) return box[a].min.x < box[b].min.x;
    return box[a].min.y < box[b].min.y;
  });
  for (size_t i : order)
    if (role[i] == 1) {
      region_of[i] = static_cast<long>(regions.size());
      regions.push_back(Shape{loops[i], {}});
    }
  for (size_t i : order) {
    if (role[i] != -1) continue;
    long best = -1;
    for (size_t j : containers[i])
      if (role[j] == 1 && (best < 0 || std::abs(area[j]) < std::abs(area[best]))) best = static_cast<long>(j);
    if (best >= 0) regions[region_of[best]].holes.push_back(loops[i]);
  }
  for (auto& r : regions) r = normalize(std::move(r));
  return regions;
}

}  // namespace matmesh
