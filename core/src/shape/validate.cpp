// Shape validation (validate.hpp): everything the MAT relies on is checked here, so that a shape that
// passes never makes a later stage fail. Crossing and touching are found with a sweep over element
// boxes and exact closest-approach candidates for lines and circular arcs (free-form curves are
// flattened finely for this test only).
#include <matmesh/validate.hpp>

#include "../geometry/box_grid.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <sstream>
#include <tuple>

namespace matmesh {
namespace {

std::string fmt(Vec2 p) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

std::string fmtNumber(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A line or arc of some loop, the unit of the crossing test.
struct Piece {
  int loop;
  int element;
  int index;            // position in the loop's piece sequence
  const Element* geom;  // the loop's own line or arc, or a line of a flattened curve
  Box box;
};

// Lines within `tol` of the curve (recursive midpoint test on the chord, depth-limited).
void flatten(const Nurbs& c, double ta, double tb, Vec2 pa, Vec2 pb, double tol, int depth, std::vector<Vec2>& out) {
  const double tm = 0.5 * (ta + tb);
  const Vec2 pm = c.at(tm);
  const Vec2 q1 = c.at(0.5 * (ta + tm)), q2 = c.at(0.5 * (tm + tb));
  const double dev = std::max({distanceToSegment(pm, pa, pb), distanceToSegment(q1, pa, pb),
                               distanceToSegment(q2, pa, pb)});
  if (depth >= 18 || (dev <= tol && depth >= 2)) {
    out.push_back(pb);
    return;
  }
  flatten(c, ta, tm, pa, pm, tol, depth + 1, out);
  flatten(c, tm, tb, pm, pb, tol, depth + 1, out);
}

// Appends the loop's pieces; lines of flattened curves are kept in `flat` (a deque: stable addresses).
void piecesOf(const Loop& loop, int loop_index, double flat_tol, std::deque<Element>& flat, std::vector<Piece>& out) {
  const size_t first = out.size();
  for (size_t i = 0; i < loop.elements.size(); ++i) {
    const Element& e = loop.elements[i];
    if (const auto* c = std::get_if<Nurbs>(&e)) {
      const auto br = c->spanBreaks();
      std::vector<Vec2> pts{c->at(c->t0())};
      for (size_t s = 0; s + 1 < br.size(); ++s) flatten(*c, br[s], br[s + 1], c->at(br[s]), c->at(br[s + 1]), flat_tol, 0, pts);
      pts.back() = c->at(c->t1());
      for (size_t k = 0; k + 1 < pts.size(); ++k) {
        if (pts[k] == pts[k + 1]) continue;
        flat.push_back(Line{pts[k], pts[k + 1]});
        out.push_back({loop_index, static_cast<int>(i), 0, &flat.back(), boundingBox(flat.back())});
      }
    } else {
      out.push_back({loop_index, static_cast<int>(i), 0, &e, boundingBox(e)});
    }
  }
  for (size_t k = first; k < out.size(); ++k) out[k].index = static_cast<int>(k - first);
}

bool onArc(const Arc& a, Vec2 p) {
  if (a.isFullCircle()) return true;
  const Vec2 d = p - a.center;
  const double ang = std::atan2(d.y, d.x);
  const double off = a.ccw ? normalizeAngle(ang - a.startAngle()) : normalizeAngle(a.startAngle() - ang);
  return off <= std::abs(a.sweep());
}

// Candidate points of closest approach between two lines/arcs: where the distance between them can be
// smallest. Each candidate is a point on `a` or on `b`; its distance to the other element is exact.
struct Candidate {
  Vec2 p;
  double d;
  bool critical = false;  // an interior closest-approach point (not an end point or a crossing)
  bool crossing = false;  // a transversal intersection (not a tangency)
};

// Intersection points of a line and an arc; `transversal` is false for a (numerical) tangency.
void lineCircleHits(const Line& l, const Arc& a, std::vector<Candidate>& out) {
  const Vec2 d = l.b - l.a, f = l.a - a.center;
  const double A = dot(d, d), B = 2 * dot(f, d), C = dot(f, f) - a.radius * a.radius;
  const double disc = B * B - 4 * A * C;
  if (A == 0 || disc < 0) return;
  const double sq = std::sqrt(disc);
  const bool transversal = sq / (2 * A) * norm(d) > 1e-9 * a.radius;
  for (double t : {(-B - sq) / (2 * A), (-B + sq) / (2 * A)}) {
    if (t < 0 || t > 1) continue;
    const Vec2 p = l.a + t * d;
    if (onArc(a, p)) out.push_back({p, 0.0, false, transversal});
  }
}

void circleCircleHits(const Arc& a, const Arc& b, std::vector<Candidate>& out) {
  const Vec2 d = b.center - a.center;
  const double D = norm(d);
  if (D == 0 || D > a.radius + b.radius || D < std::abs(a.radius - b.radius)) return;
  const double x = (D * D + a.radius * a.radius - b.radius * b.radius) / (2 * D);
  const double h = std::sqrt(std::max(0.0, a.radius * a.radius - x * x));
  const Vec2 u = d / D, m = a.center + x * u;
  for (double s : {-1.0, 1.0}) {
    const Vec2 p = m + s * h * perpLeft(u);
    if (onArc(a, p) && onArc(b, p)) out.push_back({p, 0.0, false, h > 1e-9 * std::min(a.radius, b.radius)});
  }
}

std::vector<Candidate> closestCandidates(const Element& a, const Element& b) {
  std::vector<Candidate> c;
  auto addOn = [&](Vec2 p, const Element& other) { c.push_back({p, distanceTo(other, p)}); };
  for (Vec2 p : {startPoint(a), endPoint(a)}) addOn(p, b);
  for (Vec2 p : {startPoint(b), endPoint(b)}) addOn(p, a);
  const auto* la = std::get_if<Line>(&a);
  const auto* lb = std::get_if<Line>(&b);
  const auto* aa = std::get_if<Arc>(&a);
  const auto* ab = std::get_if<Arc>(&b);
  if (la && lb) {
    const Vec2 r = la->b - la->a, s = lb->b - lb->a;
    const double den = cross(r, s);
    if (den != 0) {
      const double t = cross(lb->a - la->a, s) / den, u = cross(lb->a - la->a, r) / den;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1) c.push_back({la->a + t * r, 0.0, false, t > 0 && t < 1 && u > 0 && u < 1});
    }
  } else if ((la && ab) || (aa && lb)) {
    const Line& l = la ? *la : *lb;
    const Arc& arc = la ? *ab : *aa;
    lineCircleHits(l, arc, c);
    // The circle point nearest the line's supporting line, towards it.
    const Vec2 foot = closestOnSegment(arc.center, l.a, l.b);
    const Vec2 dir = foot - arc.center;
    if (norm(dir) > 0) {
      const Vec2 q = arc.center + arc.radius * dir / norm(dir);
      if (onArc(arc, q)) c.push_back({q, distanceToSegment(q, l.a, l.b), true});
    }
  } else if (aa && ab) {
    circleCircleHits(*aa, *ab, c);
    const Vec2 d = ab->center - aa->center;
    if (norm(d) > 0) {
      const Vec2 u = d / norm(d);
      for (double s : {-1.0, 1.0}) {
        const Vec2 qa = aa->center + s * aa->radius * u, qb = ab->center + s * ab->radius * u;
        if (onArc(*aa, qa)) c.push_back({qa, distanceTo(b, qa), true});
        if (onArc(*ab, qb)) c.push_back({qb, distanceTo(a, qb), true});
      }
    }
  }
  return c;
}

// Where two pieces come within eps of each other, away from the vertices they share. Adjacent pieces
// of a loop meet at their common end point by construction and may stay close to each other near it
// at a sharp corner, which is legitimate; for them only crossings and end points lying on the other
// piece (an overlap) count.
std::optional<Candidate> contact(const Piece& p, const Piece& q, double eps, const std::vector<Vec2>& shared) {
  std::optional<Candidate> best;
  // Most candidate pairs are two lines far apart: reject them cheaply first.
  const auto* lp = std::get_if<Line>(p.geom);
  const auto* lq = std::get_if<Line>(q.geom);
  if (lp && lq && orient(lp->a, lp->b, lq->a) * orient(lp->a, lp->b, lq->b) > 0 &&
      distanceToSegment(lq->a, lp->a, lp->b) > eps && distanceToSegment(lq->b, lp->a, lp->b) > eps &&
      distanceToSegment(lp->a, lq->a, lq->b) > eps && distanceToSegment(lp->b, lq->a, lq->b) > eps)
    return best;
  const double keep_away = 16 * eps;
  for (const Candidate& c : closestCandidates(*p.geom, *q.geom)) {
    if (c.d > eps || (c.critical && !shared.empty())) continue;
    bool near_shared = false;
    for (Vec2 v : shared) near_shared = near_shared || distance(c.p, v) <= keep_away;
    if (near_shared) continue;
    if (!best || c.d < best->d || (c.d == best->d && c.crossing && !best->crossing)) best = c;
  }
  return best;
}

std::string loopName(int loop, bool loose) {
  if (loose) return "loop " + std::to_string(loop + 1);
  return loop == 0 ? "outer loop" : "hole " + std::to_string(loop);
}

Issue error(int loop, int element, bool loose, std::string what) {
  Issue i;
  i.loop = loop;
  i.element = element;
  i.loose = loose;
  i.what = std::move(what);
  return i;
}

// Checks on each loop alone: finite numbers, element consistency, closure, zero length, fold-backs.
// (Area comes last, after the scale and crossing checks that explain most zero areas better.)
void checkElements(const Loop& loop, int li, bool loose, double diagonal, const Tolerances& tol,
                   std::vector<Issue>& out) {
  const size_t n = loop.elements.size();
  if (n == 0) {
    out.push_back(error(li, -1, loose, "empty loop"));
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    const Element& e = loop.elements[i];
    const int ei = static_cast<int>(i);
    if (const auto* c = std::get_if<Nurbs>(&e)) {
      const std::string why = c->check();
      if (!why.empty()) out.push_back(error(li, ei, loose, why));
      continue;
    }
    if (const auto* l = std::get_if<Line>(&e)) {
      if (!isFinite(l->a) || !isFinite(l->b)) out.push_back(error(li, ei, loose, "line end point is not finite"));
      else if (distance(l->a, l->b) < tol.zero * diagonal)
        out.push_back(error(li, ei, loose, "zero-length line"));
      continue;
    }
    const auto& a = std::get<Arc>(e);
    if (!isFinite(a.center) || !isFinite(a.start) || !isFinite(a.end) || !std::isfinite(a.radius))
      out.push_back(error(li, ei, loose, "arc has a coordinate that is not finite"));
    else if (!(a.radius > tol.zero * diagonal))
      out.push_back(error(li, ei, loose, "arc radius " + fmtNumber(a.radius) + " is not positive"));
    else if (std::abs(distance(a.start, a.center) - a.radius) > tol.gap * diagonal ||
             std::abs(distance(a.end, a.center) - a.radius) > tol.gap * diagonal)
      out.push_back(error(li, ei, loose, "arc end points are not on its circle"));
    else if (!a.isFullCircle() && distance(a.start, a.end) < tol.zero * diagonal &&
             a.radius * std::abs(a.sweep()) < tol.zero * diagonal)
      out.push_back(error(li, ei, loose, "zero-length arc"));
  }
  if (!out.empty()) return;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 end = endPoint(loop.elements[i]), next = startPoint(loop.elements[(i + 1) % n]);
    if (end != next) {
      out.push_back(error(li, static_cast<int>(i), loose,
                          "open loop: gap of " + fmtNumber(distance(end, next)) + " between " + fmt(end) +
                              " and the next element's start " + fmt(next)));
      return;
    }
    if (n > 1) {
      // A loop that turns back on itself (a spike of zero angle) encloses nothing at that vertex.
      const Vec2 tin = tangentAt(loop.elements[i], 1.0), tout = tangentAt(loop.elements[(i + 1) % n], 0.0);
      if (dot(tin, tout) < 0 && std::abs(cross(tin, tout)) < 1e-9)
        out.push_back(error(li, static_cast<int>((i + 1) % n), loose, "the loop folds back on itself at " + fmt(end)));
    }
  }
}

// Crossing and touching between any two pieces of any loops; candidate pairs come from a grid of
// piece boxes grown by eps.
void checkContacts(const std::vector<const Loop*>& loops, bool loose, double diagonal, const Tolerances& tol,
                   std::vector<Issue>& out) {
  const double eps = tol.gap * diagonal;
  std::vector<Piece> pieces;
  std::deque<Element> flat;
  std::vector<int> piece_count(loops.size());
  size_t total = 0;
  for (const Loop* l : loops) total += l->elements.size();
  pieces.reserve(total);
  for (size_t l = 0; l < loops.size(); ++l) {
    const size_t before = pieces.size();
    piecesOf(*loops[l], static_cast<int>(l), 0.1 * eps, flat, pieces);
    piece_count[l] = static_cast<int>(pieces.size() - before);
  }
  Box all;
  for (const Piece& p : pieces) all.add(p.box);
  BoxGrid grid(all, pieces.size(), eps);
  for (size_t k = 0; k < pieces.size(); ++k) {
    if (const auto* l = std::get_if<Line>(pieces[k].geom)) grid.insertSegment(static_cast<int>(k), l->a, l->b);
    else grid.insert(static_cast<int>(k), pieces[k].box);
  }
  grid.finish();
  grid.forEachOverlappingPair([&](int a, int b) {
    const Piece& p = pieces[a];
    const Piece& q = pieces[b];
    std::vector<Vec2> shared;
    if (p.loop == q.loop) {
      const int m = piece_count[p.loop];
      const int d = (p.index - q.index + m) % m;
      if (d == 1 || m == 2) shared.push_back(startPoint(*p.geom));  // q ends where p starts
      if (d == m - 1 || m == 2) shared.push_back(endPoint(*p.geom));
    }
    const auto hit = contact(p, q, eps, shared);
    if (!hit) return true;
    // Name the pair in loop order.
    const Piece& first = std::tie(p.loop, p.element) < std::tie(q.loop, q.element) ? p : q;
    const Piece& second = &first == &p ? q : p;
    Issue i = error(first.loop, first.element, loose, "");
    i.other_loop = second.loop;
    i.other_element = second.element;
    if (p.loop == q.loop)
      i.what = std::string("self-intersecting loop: it ") + (hit->crossing ? "crosses itself" : "touches itself") +
               " at " + fmt(hit->p);
    else
      i.what = std::string("loops ") + (hit->crossing ? "cross" : "touch") + " at " + fmt(hit->p);
    out.push_back(std::move(i));
    return false;
  });
}

void checkScale(const std::vector<const Loop*>& loops, double diagonal, std::vector<Issue>& out, bool loose) {
  double largest = 0;
  for (const Loop* l : loops) {
    const Box b = l->boundingBox();
    largest = std::max({largest, std::abs(b.min.x), std::abs(b.min.y), std::abs(b.max.x), std::abs(b.max.y)});
  }
  if (!std::isfinite(largest) || largest > 1e150)
    out.push_back(error(-1, -1, loose, "coordinates too large (up to " + fmtNumber(largest) + ")"));
  else if (!(diagonal > 1e-150))
    out.push_back(error(-1, -1, loose, "shape too small (bounding-box diagonal " + fmtNumber(diagonal) + ")"));
  else if (largest > 1e6 * diagonal)
    out.push_back(error(-1, -1, loose,
                        "coordinates too large for the shape's size (up to " + fmtNumber(largest) +
                            " for a shape " + fmtNumber(diagonal) + " across): move it near the origin"));
}

std::vector<Issue> checkLoops(const std::vector<const Loop*>& loops, bool loose, double diagonal,
                              const Tolerances& tol) {
  std::vector<Issue> out;
  for (size_t l = 0; l < loops.size(); ++l) {
    checkElements(*loops[l], static_cast<int>(l), loose, diagonal, tol, out);
    if (hasErrors(out)) return out;
  }
  checkScale(loops, diagonal, out, loose);
  if (hasErrors(out)) return out;
  checkContacts(loops, loose, diagonal, tol, out);
  if (hasErrors(out)) return out;
  for (size_t l = 0; l < loops.size(); ++l)
    if (!(std::abs(loops[l]->signedArea()) > tol.zero * diagonal * tol.zero * diagonal)) {
      out.push_back(error(static_cast<int>(l), -1, loose, "loop encloses no area"));
      return out;
    }
  return out;
}

std::vector<Issue> tidyLoop(Loop& loop, int li, bool loose, double diagonal, const Tolerances& tol) {
  std::vector<Issue> warnings;
  std::vector<Element> kept;
  for (size_t i = 0; i < loop.elements.size(); ++i) {
    const Element& e = loop.elements[i];
    const bool closed_curve = startPoint(e) == endPoint(e) && kindOf(e) != ElementKind::Line;
    const double len = length(e);
    if (std::isfinite(len) && len < tol.zero * diagonal && !(closed_curve && len > 0)) {
      Issue w = error(li, static_cast<int>(i), loose,
                      std::string("dropped a zero-length ") + kindName(kindOf(e)) + " (length " + fmtNumber(len) + ")");
      w.severity = Issue::Severity::Warning;
      warnings.push_back(std::move(w));
      continue;
    }
    kept.push_back(e);
  }
  // Close joints whose gap is within tolerance, exactly: the next element starts at this one's end.
  const size_t n = kept.size();
  for (size_t i = 0; i < n && n > 1; ++i) {
    const Vec2 end = endPoint(kept[i]);
    Element& next = kept[(i + 1) % n];
    if (startPoint(next) == end || !(distance(startPoint(next), end) <= tol.gap * diagonal)) continue;
    setStartPoint(next, end);
  }
  loop.elements = std::move(kept);
  return warnings;
}

}  // namespace

std::string Issue::where() const {
  std::string w;
  auto part = [&](int l, int e) {
    std::string s = l < 0 ? "" : loopName(l, loose);
    if (e >= 0) s += (s.empty() ? "" : ", ") + std::string("element ") + std::to_string(e + 1);
    return s;
  };
  w = part(loop, element);
  if (other_loop >= 0) w += " and " + part(other_loop, other_element);
  return w;
}

std::string Issue::message() const {
  const std::string w = where();
  return w.empty() ? what : what + ", " + w;
}

bool hasErrors(const std::vector<Issue>& issues) {
  return std::any_of(issues.begin(), issues.end(), [](const Issue& i) { return i.severity == Issue::Severity::Error; });
}

std::vector<Issue> validateLoops(const std::vector<Loop>& loops, double diagonal, const Tolerances& tol) {
  std::vector<const Loop*> ptrs;
  for (const auto& l : loops) ptrs.push_back(&l);
  return checkLoops(ptrs, true, diagonal, tol);
}

std::vector<Issue> validate(const Shape& shape, const Tolerances& tol) {
  std::vector<const Loop*> loops{&shape.outer};
  for (const auto& h : shape.holes) loops.push_back(&h);
  Box box;
  for (const Loop* l : loops) box.add(l->boundingBox());
  std::vector<Issue> out = checkLoops(loops, false, box.diagonal(), tol);
  if (hasErrors(out)) return out;
  // Loops do not cross, so one point of a hole decides where the whole hole lies.
  Box all;
  std::vector<Box> boxes;
  for (const auto& h : shape.holes) boxes.push_back(h.boundingBox()), all.add(boxes.back());
  BoxGrid grid(all, boxes.size());
  for (size_t k = 0; k < boxes.size(); ++k) grid.insert(static_cast<int>(k), boxes[k]);
  grid.finish();
  for (size_t k = 0; k < shape.holes.size(); ++k) {
    const Vec2 probe = startPoint(shape.holes[k].elements.front());
    if (windingNumber(shape.outer, probe) == 0) {
      out.push_back(error(static_cast<int>(k + 1), -1, false, "hole lies outside the outer loop"));
      return out;
    }
    grid.query(Box{probe, probe}, [&](int j) {
      if (static_cast<size_t>(j) == k || windingNumber(shape.holes[j], probe) == 0) return true;
      out.push_back(error(static_cast<int>(k + 1), -1, false, "hole lies inside hole " + std::to_string(j + 1)));
      return false;
    });
    if (hasErrors(out)) return out;
  }
  return out;
}

std::vector<Issue> tidy(Shape& shape, const Tolerances& tol) {
  const double diagonal = shape.boundingBox().diagonal();
  auto w = tidyLoop(shape.outer, 0, false, diagonal, tol);
  for (size_t k = 0; k < shape.holes.size(); ++k) {
    auto hw = tidyLoop(shape.holes[k], static_cast<int>(k + 1), false, diagonal, tol);
    w.insert(w.end(), hw.begin(), hw.end());
  }
  std::erase_if(shape.holes, [](const Loop& l) { return l.elements.empty(); });
  return w;
}

std::vector<Issue> tidy(std::vector<Loop>& loops, double diagonal, const Tolerances& tol) {
  std::vector<Issue> w;
  for (size_t k = 0; k < loops.size(); ++k) {
    auto lw = tidyLoop(loops[k], static_cast<int>(k), true, diagonal, tol);
    w.insert(w.end(), lw.begin(), lw.end());
  }
  return w;
}

}  // namespace matmesh
