// The offset (grass-fire) contours at a distance h (Gursoy & Patrikalakis 3.2: "the offset of distance
// h of the boundary ... directed towards the interior"), cut from the Voronoi regions of the MAT (3.3).
//
// In the Voronoi region of element e every point's distance to the boundary is its distance to e, so
// the contour there is e's own offset: a parallel line, a concentric arc of radius R ∓ h, or an arc of
// radius h about a reflex vertex. A region is the union of the normal segments from its element to its
// far boundary (the MA branches and Voronoi edges), so walking the region's cycle with the region on
// the left (element first, then the far boundary back), the radius r rises through h, falls through h,
// and so on: each stretch of the far boundary with r > h lies over one piece of the offset, which runs
// in the element's direction from the falling crossing to the rising one. The crossings are found per
// branch, once, so the two regions on either side of a branch see the same points, and a piece ending
// at a crossing continues in the region across the branch: following those links closes the loops.
//
// Robustness. r is monotone between the branch's end points and the interior extrema of its radius
// function (t = 0 of a Hypot, the axis directions of a conic), so each monotone stretch holds at most
// one crossing, found by bisection. Whether a point is unburnt (r > h, strictly) is decided once per
// branch point from its h, so the crossings alternate around every region whatever the rounding, and
// an h exactly at a stage is no special case: a branch at constant radius h counts as burnt, an initial
// branch point at h splits the contour there. A crossing point is then recomputed as the intersection
// of the two elements' offsets nearest the traced one where they cross at a fair angle (which puts it
// at distance h from both to rounding), else projected from the traced point onto the offset, and
// both pieces meeting there share it, so loops close exactly. Just below a stage the ends of a
// vanishing piece may come out in the wrong order (see pieceElement).
//
// O(n) for n branches and half-edges, plus a bisection (≤ 200 steps) per crossing.
#include <matmesh/mat.hpp>

#include <algorithm>
#include <cmath>

namespace matmesh {
namespace {

// The offset of a MAT element at distance h: a line (point and unit direction) or a circle.
struct OffsetCurve {
  bool line = true;
  Vec2 p;  // a point of the line; the circle's centre
  Vec2 d;  // line: unit direction, the element's
  double radius = 0.0;
};

OffsetCurve offsetCurve(const MatElement& e, double h) {
  switch (e.kind) {
    case MatElement::Kind::Line: {
      const Vec2 d = (e.end - e.start) / distance(e.start, e.end);
      return {true, e.start + h * perpLeft(d), d, 0.0};
    }
    case MatElement::Kind::Arc:
      return {false, e.center, {}, e.ccw ? e.radius - h : e.radius + h};
    case MatElement::Kind::ReflexVertex:
      return {false, e.center, {}, h};
  }
  return {};
}

Vec2 project(const OffsetCurve& o, Vec2 x) {
  if (o.line) return o.p + dot(x - o.p, o.d) * o.d;
  const double n = distance(o.p, x);
  return n > 0 ? o.p + (o.radius / n) * (x - o.p) : o.p + Vec2{o.radius, 0.0};
}

// Unit tangent of an offset at a point on it.
Vec2 tangentAt(const OffsetCurve& o, Vec2 p) {
  if (o.line) return o.d;
  const Vec2 r = p - o.p;
  const double n = norm(r);
  return n > 0 ? perpLeft(r) / n : Vec2{1.0, 0.0};
}

// The intersection of two offsets nearest to x, when they cross at an angle whose sine is at least
// kMinCrossing. Where they nearly touch (the normal at a G1 joint or at a reflex vertex, an initial
// branch point) rounding moves their intersection along the common tangent by ~ε·R/sin θ, which for
// the huge radii of biarcs is far more than the traced point's error: the caller keeps the traced one.
constexpr double kMinCrossing = 1e-3;

bool crossingPoint(const OffsetCurve& a, const OffsetCurve& b, Vec2 x, Vec2& out) {
  Vec2 cand[2];
  int n = 0;
  if (a.line && b.line) {
    const double c = cross(a.d, b.d);
    if (std::abs(c) < kMinCrossing) return false;
    cand[n++] = a.p + (cross(b.p - a.p, b.d) / c) * a.d;
  } else if (a.line || b.line) {
    const OffsetCurve& l = a.line ? a : b;
    const OffsetCurve& k = a.line ? b : a;
    const Vec2 f = l.p + dot(k.p - l.p, l.d) * l.d;
    const double s2 = k.radius * k.radius - dot(f - k.p, f - k.p);
    if (s2 < 0) return false;
    cand[n++] = f + std::sqrt(s2) * l.d;
    cand[n++] = f - std::sqrt(s2) * l.d;
  } else {
    const Vec2 dc = b.p - a.p;
    const double d = norm(dc);
    if (d == 0) return false;
    const Vec2 u = dc / d;
    const double along = (d * d + a.radius * a.radius - b.radius * b.radius) / (2 * d);
    const double s2 = a.radius * a.radius - along * along;
    if (s2 < 0) return false;
    cand[n++] = a.p + along * u + std::sqrt(s2) * perpLeft(u);
    cand[n++] = a.p + along * u - std::sqrt(s2) * perpLeft(u);
  }
  out = cand[0];
  for (int i = 1; i < n; ++i)
    if (distance(cand[i], x) < distance(out, x)) out = cand[i];
  return std::abs(cross(tangentAt(a, out), tangentAt(b, out))) >= kMinCrossing;
}

// A point where r passes through h on a branch; `up` when r rises through h going from t0 to t1.
struct Crossing {
  Vec2 x;
  bool up = false;
};

// Parameters from t0 to t1 between which the branch's radius function is monotone.
std::vector<double> monotoneBreaks(const MaBranch& b) {
  const double lo = std::min(b.t0, b.t1), hi = std::max(b.t0, b.t1);
  std::vector<double> inner;
  if (b.r.of == RadiusFunction::Of::Hypot ||
      (b.r.of == RadiusFunction::Of::Rho && b.curve.kind == MaCurve::Kind::Line)) {
    inner.push_back(0.0);
  } else if (b.r.of == RadiusFunction::Of::Rho && b.curve.den1 != 0) {
    const double k0 = std::ceil((lo - b.curve.axis) / kPi), k1 = std::floor((hi - b.curve.axis) / kPi);
    for (double k = k0; k <= k1; ++k) inner.push_back(b.curve.axis + k * kPi);
  }
  std::erase_if(inner, [&](double t) { return !(t > lo && t < hi); });
  std::sort(inner.begin(), inner.end());
  if (b.t1 < b.t0) std::reverse(inner.begin(), inner.end());
  std::vector<double> ts{b.t0};
  ts.insert(ts.end(), inner.begin(), inner.end());
  ts.push_back(b.t1);
  return ts;
}

std::vector<Crossing> branchCrossings(const MedialAxis& m, const MaBranch& b, double h) {
  const std::vector<double> ts = monotoneBreaks(b);
  std::vector<double> r(ts.size());
  for (size_t k = 0; k < ts.size(); ++k) r[k] = b.radius(ts[k]);
  // The end points' state comes from the branch points, so every branch meeting there agrees on it.
  if (b.start >= 0) r.front() = m.branch_points[b.start].h;
  if (b.end >= 0) r.back() = m.branch_points[b.end].h;
  const OffsetCurve oa = offsetCurve(m.elements[b.element_a], h),
                    ob = offsetCurve(m.elements[b.element_b], h);
  const double snap = 1e3 * std::max(m.tolerance, 1e-300);
  std::vector<Crossing> out;
  for (size_t k = 0; k + 1 < ts.size(); ++k) {
    const bool above0 = r[k] > h, above1 = r[k + 1] > h;
    if (above0 == above1) continue;
    double ta = ts[k], tb = ts[k + 1];
    for (int i = 0; i < 200; ++i) {
      const double tm = 0.5 * (ta + tb);
      if (tm == ta || tm == tb) break;
      ((b.radius(tm) > h) == above0 ? ta : tb) = tm;
    }
    const Vec2 traced = b.at(0.5 * (ta + tb));
    Vec2 x;
    if (!crossingPoint(oa, ob, traced, x) || distance(x, traced) > snap) x = project(oa, traced);
    out.push_back({x, above1});
  }
  return out;
}

// One piece of a contour: the offset of `element` between two crossings, identified by their global
// index (crossings of branch b are numbered from first[b]).
struct Piece {
  int element = -1;
  int from = -1, to = -1;
};

// The largest sweep a piece of element e's offset can have: the element's own for an arc, at most π
// for a reflex vertex (the angle between its two normals).
double largestSweep(const MatElement& e) {
  if (e.kind == MatElement::Kind::ReflexVertex) return kPi;
  return std::abs(Arc{e.center, e.radius, e.start, e.end, e.ccw}.sweep());
}

Element pieceElement(const MatElement& e, double h, Vec2 p, Vec2 q) {
  if (e.kind == MatElement::Kind::Line) return Line{p, q};
  // Arcs turn like their element; a reflex vertex's like the loop there, to the right.
  const bool ccw = e.kind == MatElement::Kind::Arc && e.ccw;
  Arc a{e.center, e.kind == MatElement::Kind::Arc ? (e.ccw ? e.radius - h : e.radius + h) : h, p, q, ccw};
  // Just below a stage a vanishing piece is as short as the axis is exact, and its two ends can come
  // out in the wrong order; taken in the element's sense it would be nearly the whole circle. The
  // short way back is the same few points, and keeps the loop closed. (A legitimate piece sweeps at
  // most the element's angle, give or take the rounding at tangent ends, far below the midpoint.)
  if (std::abs(a.sweep()) > 0.5 * (largestSweep(e) + 2 * kPi)) a.ccw = !a.ccw;
  return a;
}

}  // namespace

std::vector<OffsetContour> offsetContours(const MedialAxis& m, double h) {
  if (!m.error.empty() || !(h > 0)) return {};
  double max_radius = 0.0;
  for (const auto& p : m.branch_points) max_radius = std::max(max_radius, p.h);
  if (!(h < max_radius)) return {};

  const int nb = static_cast<int>(m.branches.size()), nh = static_cast<int>(m.half_edges.size());
  std::vector<int> first(nb + 1, 0);
  std::vector<Crossing> crossings;
  for (int b = 0; b < nb; ++b) {
    first[b] = static_cast<int>(crossings.size());
    const auto c = branchCrossings(m, m.branches[b], h);
    crossings.insert(crossings.end(), c.begin(), c.end());
  }
  first[nb] = static_cast<int>(crossings.size());

  // Around each region from its element: rising crossings end pieces, the next falling one starts it.
  std::vector<Piece> pieces;
  std::vector<int> starting(crossings.size(), -1);
  for (const auto& region : m.regions) {
    std::vector<std::pair<int, bool>> seq;  // crossing, rising in this region's direction
    int he = region.half_edge, steps = 0;
    do {
      if (he < 0 || he >= nh || ++steps > nh) return {};  // not a cycle: checkMedialAxis says where
      const HalfEdge& e = m.half_edges[he];
      if (e.kind == HalfEdge::Kind::Branch) {
        const int a = first[e.index], z = first[e.index + 1];
        for (int k = 0; k < z - a; ++k) {
          const int c = e.reversed ? z - 1 - k : a + k;
          seq.push_back({c, crossings[c].up != e.reversed});
        }
      }
      he = e.next;
    } while (he != region.half_edge);
    for (size_t k = 0; k + 1 < seq.size(); k += 2) {
      // The states alternate by construction; a region that says otherwise is not a Voronoi region.
      if (!seq[k].second || seq[k + 1].second) return {};
      starting[seq[k + 1].first] = static_cast<int>(pieces.size());
      pieces.push_back({region.element, seq[k + 1].first, seq[k].first});
    }
  }

  std::vector<OffsetContour> out;
  std::vector<char> used(pieces.size(), 0);
  const double tiny = 1e-3 * m.tolerance;
  for (size_t p0 = 0; p0 < pieces.size(); ++p0) {
    if (used[p0]) continue;
    OffsetContour c;
    bool closed = false;
    for (int p = static_cast<int>(p0); p >= 0 && !used[p]; p = starting[pieces[p].to]) {
      used[p] = 1;
      const Piece& pc = pieces[p];
      const Vec2 a = crossings[pc.from].x, b = crossings[pc.to].x;
      if (distance(a, b) > tiny) {
        c.loop.elements.push_back(pieceElement(m.elements[pc.element], h, a, b));
        c.elements.push_back(pc.element);
      }
      closed = starting[pc.to] == static_cast<int>(p0);
    }
    if (closed && !c.loop.elements.empty()) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace matmesh
