// Shape validation (validate.hpp): everything the MAT relies on is checked here, so that a shape that
// passes never makes a later stage fail. Crossing and touching are found with a grid over element
// boxes (or, where long lines crowd it, a sweep line and a grid of their end points) and exact
// closest-approach candidates for lines and circular arcs (free-form curves are flattened finely for
// this test only).
#include <matmesh/validate.hpp>

#include "../geometry/box_grid.hpp"
#include "../geometry/segment_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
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
  double t0 = 0, t1 = 0;  // a flattened curve's line: the curve's parameters at its ends
};

// Lines within `tol` of the curve (recursive midpoint test on the chord, depth-limited), as the
// parameters and points of their ends after (ta, pa).
void flatten(const Nurbs& c, double ta, double tb, Vec2 pa, Vec2 pb, double tol, int depth,
             std::vector<std::pair<double, Vec2>>& out) {
  const double tm = 0.5 * (ta + tb);
  const Vec2 pm = c.at(tm);
  const Vec2 q1 = c.at(0.5 * (ta + tm)), q2 = c.at(0.5 * (tm + tb));
  const double dev = std::max({distanceToSegment(pm, pa, pb), distanceToSegment(q1, pa, pb),
                               distanceToSegment(q2, pa, pb)});
  if (depth >= 18 || (dev <= tol && depth >= 2)) {
    out.emplace_back(tb, pb);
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
      std::vector<std::pair<double, Vec2>> pts{{c->t0(), c->at(c->t0())}};
      for (size_t s = 0; s + 1 < br.size(); ++s)
        flatten(*c, br[s], br[s + 1], c->at(br[s]), c->at(br[s + 1]), flat_tol, 0, pts);
      pts.back().second = c->at(c->t1());
      for (size_t k = 0; k + 1 < pts.size(); ++k) {
        if (pts[k].second == pts[k + 1].second) continue;
        flat.push_back(Line{pts[k].second, pts[k + 1].second});
        out.push_back({loop_index, static_cast<int>(i), 0, &flat.back(), boundingBox(flat.back()), pts[k].first,
                       pts[k + 1].first});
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
    if (onArc(a, p)) out.push_back({p, distanceTo(a, p), false, transversal});
  }
}

// Intersection points of two circles, each kept with its true distance to both arcs. Circles that
// (nearly) coincide have no well-defined intersection points (the formula then gives points far off
// both circles): their arcs overlap exactly when an end point of one lies on the other, which the end
// point candidates find.
void circleCircleHits(const Arc& a, const Arc& b, std::vector<Candidate>& out) {
  const Vec2 d = b.center - a.center;
  const double D = norm(d);
  const bool apart = D > a.radius + b.radius || D < std::abs(a.radius - b.radius);
  if (D <= 1e-9 * std::max(a.radius, b.radius) || apart) return;
  const double x = 0.5 * (D + (a.radius - b.radius) * (a.radius + b.radius) / D);
  const double h = std::sqrt(std::max(0.0, (a.radius - x) * (a.radius + x)));
  const Vec2 u = d / D, m = a.center + x * u;
  for (double s : {-1.0, 1.0}) {
    const Vec2 p = m + s * h * perpLeft(u);
    const bool transversal = h > 1e-9 * std::min(a.radius, b.radius);
    if (onArc(a, p) && onArc(b, p))
      out.push_back({p, std::max(distanceTo(a, p), distanceTo(b, p)), false, transversal});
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
      const Vec2 p = la->a + t * r;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1)
        c.push_back({p, distanceToSegment(p, lb->a, lb->b), false, t > 0 && t < 1 && u > 0 && u < 1});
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

// Whether two pieces of a loop cross where the curves they stand for do: lines and arcs are exact, a
// flattened curve's line (within 0.1 eps of the curve) is flattened again over its stretch within
// `tol`, since two curves closer to each other than the flattening may have lines that cross.
bool crossesExactly(const Piece& p, const Piece& q, const Loop& loop, double tol) {
  auto refined = [&](const Piece& piece) {
    const auto* c = std::get_if<Nurbs>(&loop.elements[piece.element]);
    if (!c) return std::vector<Element>{*piece.geom};
    std::vector<std::pair<double, Vec2>> pts{{piece.t0, c->at(piece.t0)}};
    flatten(*c, piece.t0, piece.t1, pts[0].second, c->at(piece.t1), tol, 0, pts);
    std::vector<Element> lines;
    for (size_t k = 0; k + 1 < pts.size(); ++k)
      if (pts[k].second != pts[k + 1].second) lines.push_back(Line{pts[k].second, pts[k + 1].second});
    return lines;
  };
  const std::vector<Element> a = refined(p), b = refined(q);
  for (const Element& ea : a)
    for (const Element& eb : b)
      for (const Candidate& c : closestCandidates(ea, eb))
        if (c.crossing) return true;
  return false;
}

// Where two pieces come closest within eps of each other, leaving out the candidates `exempt` explains
// (near a vertex the pieces share).
template <class Exempt>
std::optional<Candidate> contact(const Piece& p, const Piece& q, double eps, const Exempt& exempt) {
  std::optional<Candidate> best;
  // Most candidate pairs are two lines far apart: reject them cheaply first.
  const auto* lp = std::get_if<Line>(p.geom);
  const auto* lq = std::get_if<Line>(q.geom);
  if (lp && lq && orient(lp->a, lp->b, lq->a) * orient(lp->a, lp->b, lq->b) > 0 &&
      distanceToSegment(lq->a, lp->a, lp->b) > eps && distanceToSegment(lq->b, lp->a, lp->b) > eps &&
      distanceToSegment(lp->a, lq->a, lq->b) > eps && distanceToSegment(lp->b, lq->a, lq->b) > eps)
    return best;
  for (const Candidate& c : closestCandidates(*p.geom, *q.geom)) {
    if (c.d > eps || exempt(c)) continue;
    if (!best || c.d < best->d || (c.d == best->d && c.crossing && !best->crossing)) best = c;
  }
  return best;
}

// Two elements a and b of a loop that follow each other directly, or with only elements shorter than
// the touching tolerance between them (at most kMaxChain), are adjacent in effect: the end of a, the
// short chain and the start of b are their common vertex. Near it they may come as close as they like,
// and at a sharp corner or a cusp they stay within the tolerance of each other for a while.
constexpr int kMaxChain = 64;

bool linked(const std::vector<bool>& short_element, int a, int b) {
  const int n = static_cast<int>(short_element.size());
  int between = 0;
  for (int k = (a + 1) % n; k != b; k = (k + 1) % n)
    if (!short_element[k] || ++between > kMaxChain) return false;
  return true;
}

// How far from their common vertex the linked elements a and b stay within the touching tolerance of
// each other, as at a sharp corner or a cusp: walking out from the vertex along each (at distances
// growing geometrically, 8 steps an octave), the distance to the other side (the other element and the
// short chain) must exceed 1.5 eps (clear of the flattened pieces, within 0.1 eps of their curves)
// before the element ends, the walk moving away from the vertex all along. Returns the smaller of the
// two walks' distances from the vertex there, or 0 when either fails: an element that ends still
// within the tolerance of the other, or turns back, touches it rather than leaving a corner.
double cornerRadius(const Loop& loop, int a, int b, double eps) {
  const int n = static_cast<int>(loop.elements.size());
  std::vector<const Element*> beside_a{&loop.elements[b]}, beside_b{&loop.elements[a]};
  for (int k = (a + 1) % n; k != b; k = (k + 1) % n) {
    beside_a.push_back(&loop.elements[k]);
    beside_b.push_back(&loop.elements[k]);
  }
  auto walk = [&](const Element& e, bool from_end, const std::vector<const Element*>& other) {
    const Vec2 vertex = from_end ? endPoint(e) : startPoint(e);
    double last_rho = 0;
    for (int k = 320; k >= 0; --k) {
      const double u = std::exp2(-k / 8.0);
      const Vec2 z = pointAt(e, from_end ? 1 - u : u);
      const double rho = distance(z, vertex);
      if (rho < last_rho - 1e-3 * eps) return 0.0;  // the slack: rounding of coordinates far from 0
      double gap = std::numeric_limits<double>::infinity();
      for (const Element* o : other) gap = std::min(gap, distanceTo(*o, z));
      if (gap > 1.5 * eps) return rho;
      last_rho = rho;
    }
    return 0.0;
  };
  return std::min(walk(loop.elements[a], true, beside_a), walk(loop.elements[b], false, beside_b));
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

// Whether long, closely spaced lines (a star's rays) give the grid quadratically many candidate pairs:
// line boxes spread evenly over the shape's box would overlap in about (m Σ w·h + Σ w · Σ h) / area
// pairs (m lines, w × h their boxes); more than 8 per piece is crowded. A finer grid does not help:
// the pairs are of overlapping boxes, whatever the cells.
bool crowded(const std::vector<Piece>& pieces, const Box& all) {
  double m = 0, w = 0, h = 0, wh = 0;
  for (const Piece& p : pieces) {
    if (!std::holds_alternative<Line>(*p.geom)) continue;
    const Vec2 size = p.box.size();
    m += 1, w += size.x, h += size.y, wh += size.x * size.y;
  }
  const double pairs = (m * wh + w * h) / (all.size().x * all.size().y);
  return pairs > 8.0 * static_cast<double>(pieces.size());
}

// Whether two lines among the pieces meet other than at a shared end point (a sweep line).
bool linesMeet(const std::vector<Piece>& pieces) {
  std::vector<std::pair<Vec2, Vec2>> lines;
  for (const Piece& p : pieces)
    if (const auto* l = std::get_if<Line>(p.geom)) lines.emplace_back(l->a, l->b);
  return segmentsMeet(lines);
}

// The pairs of pieces that may come within eps of each other when no two lines meet (linesMeet is
// false), sorted as forEachOverlappingPair gives them: two such lines come closest at an end point of
// one of them, so a line is paired with the lines that have an end point within 2 eps of it (the slack
// covers the rounding of the crossing candidate of two nearly parallel lines that do not cross), and
// with the arcs in the cells along it whose boxes meet its own grown by 2 eps; an arc with the arcs
// whose boxes meet its own. End points and arcs go into grids of their own, which long lines do not
// crowd.
std::vector<std::pair<int, int>> nearPairs(const std::vector<Piece>& pieces, const Box& all, double eps) {
  std::vector<std::pair<Vec2, int>> ends;  // (end point, its line's piece)
  size_t arc_count = 0;
  for (size_t k = 0; k < pieces.size(); ++k) {
    if (const auto* l = std::get_if<Line>(pieces[k].geom)) {
      ends.emplace_back(l->a, static_cast<int>(k));
      ends.emplace_back(l->b, static_cast<int>(k));
    } else {
      ++arc_count;
    }
  }
  BoxGrid end_grid(all, ends.size(), eps), arc_grid(all, arc_count, eps);
  for (size_t e = 0; e < ends.size(); ++e)
    end_grid.insert(static_cast<int>(e), Box{ends[e].first, ends[e].first});
  for (size_t k = 0; k < pieces.size(); ++k)
    if (!std::holds_alternative<Line>(*pieces[k].geom)) arc_grid.insert(static_cast<int>(k), pieces[k].box);
  end_grid.finish();
  arc_grid.finish();
  std::vector<std::pair<int, int>> pairs;
  for (size_t k = 0; k < pieces.size(); ++k) {
    const int i = static_cast<int>(k);
    auto add = [&](int j) {
      if (j != i) pairs.emplace_back(std::min(i, j), std::max(i, j));
      return true;
    };
    const auto* l = std::get_if<Line>(pieces[k].geom);
    if (!l) {
      // The grid stores boxes grown by eps / 2: the query box is grown alike.
      arc_grid.query(Box{pieces[k].box.min - Vec2{eps / 2}, pieces[k].box.max + Vec2{eps / 2}}, add);
      continue;
    }
    // Most end points in the capsule's cells are farther from the line's supporting line (cheaper).
    const Vec2 d = l->b - l->a;
    const double reach = 2 * eps * norm(d);
    end_grid.queryCapsule(l->a, l->b, 2 * eps, [&](int e) {
      const Vec2 p = ends[e].first;
      if (std::abs(cross(d, p - l->a)) <= reach && distanceToSegment(p, l->a, l->b) <= 2 * eps)
        add(ends[e].second);
      return true;
    });
    arc_grid.queryCapsule(l->a, l->b, 2 * eps, add);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// Crossing and touching between any two pieces of any loops; candidate pairs come from a grid of
// piece boxes grown by eps, or, when its cells are crowded and no two lines cross, from nearPairs.
// Within a loop, contacts that a common vertex explains are left out: those within 16 eps of it, and
// those within the reach of the corner it makes (cornerRadius).
void checkContacts(const std::vector<const Loop*>& loops, bool loose, double diagonal, const Tolerances& tol,
                   std::vector<Issue>& out) {
  const double eps = tol.gap * diagonal, near = 16 * eps;
  std::vector<Piece> pieces;
  std::deque<Element> flat;
  std::vector<int> piece_count(loops.size());
  std::vector<std::vector<bool>> short_element(loops.size());
  size_t total = 0;
  for (const Loop* l : loops) total += l->elements.size();
  pieces.reserve(total);
  for (size_t l = 0; l < loops.size(); ++l) {
    const size_t before = pieces.size();
    piecesOf(*loops[l], static_cast<int>(l), 0.1 * eps, flat, pieces);
    piece_count[l] = static_cast<int>(pieces.size() - before);
    for (const Element& e : loops[l]->elements) short_element[l].push_back(length(e) <= eps);
  }
  std::map<std::tuple<int, int, int>, double> radius_of;  // (loop, a, b) → cornerRadius, when needed
  auto corner = [&](int l, int a, int b) {
    const auto key = std::make_tuple(l, a, b);
    auto it = radius_of.find(key);
    if (it == radius_of.end()) it = radius_of.emplace(key, cornerRadius(*loops[l], a, b, eps)).first;
    return it->second;
  };
  auto check = [&](int ia, int ib) {
    const Piece& p = pieces[ia];
    const Piece& q = pieces[ib];
    std::optional<Candidate> hit;
    if (p.loop != q.loop) {
      hit = contact(p, q, eps, [](const Candidate&) { return false; });
    } else if (p.element == q.element) {
      // Pieces of one flattened curve: consecutive ones share an end point.
      std::vector<Vec2> shared;
      const int m = piece_count[p.loop];
      const int d = (p.index - q.index + m) % m;
      if (d == 1 || m == 2) shared.push_back(startPoint(*p.geom));  // q ends where p starts
      if (d == m - 1 || m == 2) shared.push_back(endPoint(*p.geom));
      hit = contact(p, q, eps, [&](const Candidate& c) {
        if (shared.empty()) return false;
        auto at = [&](Vec2 v) { return distance(c.p, v) <= near; };
        return c.critical || std::any_of(shared.begin(), shared.end(), at);
      });
    } else {
      const Loop& loop = *loops[p.loop];
      const int n = static_cast<int>(loop.elements.size());
      const auto& se = short_element[p.loop];
      std::vector<std::pair<int, int>> links;
      if (linked(se, p.element, q.element)) links.emplace_back(p.element, q.element);
      if (linked(se, q.element, p.element)) links.emplace_back(q.element, p.element);
      hit = contact(p, q, eps, [&](const Candidate& c) {
        for (const auto& [a, b] : links) {
          const Vec2 va = endPoint(loop.elements[a]), vb = startPoint(loop.elements[b]);
          double from_vertex = std::min(distance(c.p, va), distance(c.p, vb));
          for (int k = (a + 1) % n; k != b; k = (k + 1) % n)
            from_vertex = std::min(from_vertex, distance(c.p, endPoint(loop.elements[k])));
          // Within a corner's reach the two sides coincide at the tolerance: a touch there is the
          // corner itself, a crossing only when the curves cross (not just their flattening).
          if (from_vertex <= near) return true;
          if (from_vertex <= corner(p.loop, a, b) && (!c.crossing || !crossesExactly(p, q, loop, 1e-3 * eps)))
            return true;
        }
        return false;
      });
    }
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
  };
  Box all;
  for (const Piece& p : pieces) all.add(p.box);
  if (crowded(pieces, all) && !linesMeet(pieces)) {
    for (const auto& [ia, ib] : nearPairs(pieces, all, eps))
      if (!check(ia, ib)) return;
    return;
  }
  BoxGrid grid(all, pieces.size(), eps);
  for (size_t k = 0; k < pieces.size(); ++k) {
    if (const auto* l = std::get_if<Line>(pieces[k].geom)) grid.insertSegment(static_cast<int>(k), l->a, l->b);
    else grid.insert(static_cast<int>(k), pieces[k].box);
  }
  grid.finish();
  grid.forEachOverlappingPair(check);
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
  // Elements shorter than the touching tolerance only join their neighbours; what is left must still
  // bound something (tidy leaves a loop of nothing but short elements whole for this).
  const double eps = tol.gap * diagonal;
  for (size_t l = 0; l < loops.size(); ++l) {
    int lines = 0, others = 0;
    for (const Element& e : loops[l]->elements)
      if (length(e) > eps) ++(kindOf(e) == ElementKind::Line ? lines : others);
    if (lines + others >= 3 || (others > 0 && lines + others == 2) || (others == 1 && lines == 0)) continue;
    out.push_back(error(static_cast<int>(l), -1, loose,
                        "degenerate loop: only " + std::to_string(lines + others) +
                            " of its elements are longer than the join tolerance " + fmtNumber(eps) +
                            " (a loop needs three, or two with an arc or a curve)"));
    return out;
  }
  checkContacts(loops, loose, diagonal, tol, out);
  if (hasErrors(out)) return out;
  for (size_t l = 0; l < loops.size(); ++l)
    if (!(std::abs(loops[l]->signedArea()) > tol.zero * diagonal * tol.zero * diagonal)) {
      out.push_back(error(static_cast<int>(l), -1, loose, "loop encloses no area"));
      return out;
    }
  return out;
}

// Drops elements shorter than the join tolerance (the touching tolerance of the checks above, so that
// nothing shorter is left to make its neighbours touch) and joins their neighbours, and closes the
// joints within the tolerance, with joinEnds. A run of short elements is dropped only while it stays
// within the tolerance of where it began, so a dense polyline keeps its shape; a loop of nothing but
// short elements is left whole, for validate to name.
std::vector<Issue> tidyLoop(Loop& loop, int li, bool loose, double diagonal, const Tolerances& tol) {
  const double eps = tol.gap * diagonal;
  const auto& es = loop.elements;
  const size_t n = es.size();
  std::vector<double> len(n);
  std::vector<bool> short_one(n);
  for (size_t i = 0; i < n; ++i) {
    const bool closed_curve = startPoint(es[i]) == endPoint(es[i]) && kindOf(es[i]) != ElementKind::Line;
    len[i] = length(es[i]);
    short_one[i] = std::isfinite(len[i]) && len[i] <= eps && !(closed_curve && len[i] > 0);
  }
  std::vector<Issue> warnings;
  const auto first_kept = std::find(short_one.begin(), short_one.end(), false);
  const size_t first = static_cast<size_t>(first_kept - short_one.begin());
  if (first == n) return warnings;
  // Walk from a kept element, so that no run of short elements straddles the loop's seam.
  std::vector<bool> keep(n, true);
  Vec2 run_start = endPoint(es[first]);
  for (size_t k = 1; k < n; ++k) {
    const size_t i = (first + k) % n;
    if (short_one[i] && distance(endPoint(es[i]), run_start) <= eps) keep[i] = false;
    else run_start = endPoint(es[i]);
  }
  std::vector<Element> kept;
  std::vector<bool> after_drop;
  for (size_t i = 0; i < n; ++i) {
    if (keep[i]) {
      kept.push_back(es[i]);
      after_drop.push_back(!keep[(i + n - 1) % n]);
      continue;
    }
    Issue w = error(li, static_cast<int>(i), loose,
                    std::string("dropped a ") + kindName(kindOf(es[i])) +
                        " shorter than the join tolerance (length " + fmtNumber(len[i]) + ")");
    w.severity = Issue::Severity::Warning;
    warnings.push_back(std::move(w));
  }
  // A dropped run leaves at most its own extent (<= eps) plus a gap (<= eps) between its neighbours.
  const size_t m = kept.size();
  for (size_t j = 0; j < m; ++j) {
    Element& prev = kept[(j + m - 1) % m];
    const double gap = distance(endPoint(prev), startPoint(kept[j]));
    if (gap <= eps || (after_drop[j] && gap <= 2 * eps)) joinEnds(prev, kept[j], eps);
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

std::string firstError(const std::vector<Issue>& issues) {
  for (const auto& i : issues) {
    if (i.severity == Issue::Severity::Error) return i.message();
  }
  return "";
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
