// The data of the medial axis transform (mat.hpp): boundary elements with reflex vertices as elements
// of their own (Gursoy & Patrikalakis 3.2), exact branch curves and radius functions (3.1, eq. 2),
// printing, and the invariant checker.
#include <matmesh/mat.hpp>

#include "../geometry/huge_pages.hpp"
#include "../geometry/prefetch.hpp"
#include "diagram.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>
#include <vector>

namespace matmesh {
namespace {

// Unit tangent of a line or arc at its start (at_end false) or end, in the element's direction.
Vec2 tangent(const Element& e, bool at_end) { return tangentAt(e, at_end ? 1.0 : 0.0); }

}  // namespace

namespace mat {

Vec2 unitTangent(const MatElement& e, bool at_end) {
  if (e.kind == MatElement::Kind::Line) return (e.end - e.start) / distance(e.start, e.end);
  const Vec2 r = (at_end ? e.end : e.start) - e.center;
  const Vec2 t = e.ccw ? perpLeft(r) : -perpLeft(r);
  return t / norm(t);
}

bool flatJoint(const std::vector<MatElement>& el, int a, int b, Vec2 near, Vec2* at) {
  bool found = false;
  for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, a}}) {
    if (el[p].next != q || el[p].kind == MatElement::Kind::ReflexVertex ||
        el[q].kind == MatElement::Kind::ReflexVertex || std::abs(jointTurn(el[p], el[q])) > kFlatAngle) {
      continue;
    }
    // Two half circles meet at two joints: the one nearer `near`.
    if (at && (!found || distance(el[p].end, near) < distance(*at, near))) *at = el[p].end;
    found = true;
  }
  return found;
}

}  // namespace mat

Vec2 closestPointOnArc(const MatElement& e, Vec2 p) {
  const Vec2 d = p - e.center;
  const double a0 = std::atan2(e.start.y - e.center.y, e.start.x - e.center.x);
  const double a1 = std::atan2(e.end.y - e.center.y, e.end.x - e.center.x);
  const bool full = e.start == e.end;
  if (norm(d) > 0) {
    const double a = std::atan2(d.y, d.x);
    // Inside the arc's angular span (measured in its sense from the start)?
    const double span = full ? 2 * kPi : normalizeAngle(e.ccw ? a1 - a0 : a0 - a1);
    const double at = normalizeAngle(e.ccw ? a - a0 : a0 - a);
    if (full || at <= span) return e.center + e.radius * d / norm(d);
  }
  return distance(p, e.start) <= distance(p, e.end) ? e.start : e.end;
}

std::vector<MatElement> matElements(const Shape& shape) {
  std::vector<MatElement> out;
  // Each line or arc, and a reflex vertex after it or a full circle's second half: at most twice.
  size_t count = shape.outer.elements.size();
  for (const auto& h : shape.holes) count += h.elements.size();
  reserveHuge(out, 2 * count);
  for (int l = 0; l <= static_cast<int>(shape.holes.size()); ++l) {
    const Loop& loop = l == 0 ? shape.outer : shape.holes[l - 1];
    const int n = static_cast<int>(loop.elements.size());
    const int first = static_cast<int>(out.size());
    // The loop as normalize would orient it (material on the left), read in place: copying the shape
    // costs a page fault per 4 KiB of elements.
    const bool flip = normalizeReverses(loop, l > 0);
    auto at = [&](int i) { return flip ? reversed(loop.elements[n - 1 - i]) : loop.elements[i]; };
    for (int i = 0; i < n; ++i) {
      const Element e = at(i);
      MatElement m;
      m.loop = l;
      m.element = i;
      m.start = startPoint(e);
      m.end = endPoint(e);
      if (const auto* a = std::get_if<Arc>(&e)) {
        m.kind = MatElement::Kind::Arc;
        m.center = a->center;
        m.radius = a->radius;
        m.ccw = a->ccw;
        if (m.start == m.end) {
          // A full circle: two half circles meeting at flat joints, so that every region has vertices.
          m.end = 2.0 * a->center - m.start;
          MatElement other = m;
          std::swap(other.start, other.end);
          out.push_back(m);
          out.push_back(other);
          continue;
        }
      }
      out.push_back(m);
      // The joint at the element's end: with the material on the left, a right turn is reflex.
      const Element next = at((i + 1) % n);
      if (mat::turn(tangent(e, true), tangent(next, false)) < -mat::kFlatAngle) {
        MatElement v;
        v.kind = MatElement::Kind::ReflexVertex;
        v.loop = l;
        v.element = (i + 1) % n;
        v.start = v.end = v.center = m.end;
        out.push_back(v);
      }
    }
    const int count = static_cast<int>(out.size()) - first;
    for (int i = 0; i < count; ++i) {
      out[first + i].prev = first + (i + count - 1) % count;
      out[first + i].next = first + (i + 1) % count;
    }
  }
  return out;
}

const char* kindName(MaCurve::Kind k) {
  switch (k) {
    case MaCurve::Kind::Line: return "line";
    case MaCurve::Kind::Parabola: return "parabola";
    case MaCurve::Kind::Ellipse: return "ellipse";
    case MaCurve::Kind::Hyperbola: return "hyperbola";
    case MaCurve::Kind::Circle: return "circle";
  }
  return "?";
}

const char* kindName(BranchPoint::Kind k) {
  switch (k) {
    case BranchPoint::Kind::Initial: return "initial";
    case BranchPoint::Kind::Intermediate: return "intermediate";
    case BranchPoint::Kind::Final: return "final";
    case BranchPoint::Kind::ConvexVertex: return "convex-vertex";
    case BranchPoint::Kind::BoundaryVertex: return "boundary-vertex";
  }
  return "?";
}

double MaCurve::rho(double t) const {
  if (kind == Kind::Line) return std::abs(t);
  // A parabola's denominator den0 (1 ∓ cos) vanishes towards its axis and would lose every digit
  // there to cancellation: the half-angle forms keep them (a nearly straight arc's bisector runs
  // close to that direction, its focus far away).
  if (den1 == -den0) return num / (2 * den0 * std::pow(std::sin(0.5 * (t - axis)), 2));
  if (den1 == den0) return num / (2 * den0 * std::pow(std::cos(0.5 * (t - axis)), 2));
  return num / (den0 + den1 * std::cos(t - axis));
}

double MaCurve::param(Vec2 p) const {
  if (kind == Kind::Line) return dot(p - origin, direction);
  return std::atan2(p.y - origin.y, p.x - origin.x);
}

double MaCurve::eccentricity() const {
  if (kind == Kind::Line) return std::numeric_limits<double>::infinity();
  return std::abs(den1 / den0);
}

std::ostream& operator<<(std::ostream& os, const MatElement& e) {
  static const char* names[] = {"line", "arc", "reflex-vertex"};
  os << names[static_cast<int>(e.kind)] << " (loop " << e.loop << ", element " << e.element << ") ";
  if (e.kind == MatElement::Kind::ReflexVertex) return os << "at (" << e.center.x << ", " << e.center.y << ")";
  os << "(" << e.start.x << ", " << e.start.y << ") -> (" << e.end.x << ", " << e.end.y << ")";
  if (e.kind == MatElement::Kind::Arc) {
    os << " about (" << e.center.x << ", " << e.center.y << ") r " << e.radius << (e.ccw ? " ccw" : " cw");
  }
  return os;
}

std::ostream& operator<<(std::ostream& os, const MaCurve& c) {
  os << kindName(c.kind);
  if (c.kind == MaCurve::Kind::Line) {
    return os << " through (" << c.origin.x << ", " << c.origin.y << ") along (" << c.direction.x << ", "
              << c.direction.y << ")";
  }
  return os << " focus (" << c.origin.x << ", " << c.origin.y << ") rho = " << c.num << " / (" << c.den0 << " + "
            << c.den1 << " cos(t - " << c.axis << "))";
}

std::ostream& operator<<(std::ostream& os, const BranchPoint& p) {
  os << kindName(p.kind) << " at (" << p.position.x << ", " << p.position.y << ") h " << p.h << " elements [";
  for (size_t i = 0; i < p.elements.size(); ++i) os << (i ? " " : "") << p.elements[i];
  os << "] branches [";
  for (size_t i = 0; i < p.branches.size(); ++i) os << (i ? " " : "") << p.branches[i];
  return os << "]";
}

std::ostream& operator<<(std::ostream& os, const MaBranch& b) {
  os << (b.voronoi_edge ? "voronoi edge " : "branch ") << "S(" << b.element_a << ", " << b.element_b << ") from "
     << b.start << " to " << b.end << ": " << b.curve << ", t " << b.t0 << " .. " << b.t1 << ", r " << b.radius(b.t0)
     << " .. " << b.radius(b.t1);
  return os;
}

std::ostream& operator<<(std::ostream& os, const OffsetStage& s) {
  os << "H " << s.h << " at [";
  for (size_t i = 0; i < s.branch_points.size(); ++i) os << (i ? " " : "") << s.branch_points[i];
  return os << "]";
}

std::ostream& operator<<(std::ostream& os, const MedialAxis& m) {
  if (!m.error.empty()) return os << "medial axis: error: " << m.error << "\n";
  os << "medial axis: " << m.elements.size() << " elements, " << m.branch_points.size() << " branch points, "
     << m.branches.size() << " branches, " << m.stages.size() << " stages\n";
  for (size_t i = 0; i < m.elements.size(); ++i) os << "  element " << i << ": " << m.elements[i] << "\n";
  for (size_t i = 0; i < m.branch_points.size(); ++i) os << "  point " << i << ": " << m.branch_points[i] << "\n";
  for (size_t i = 0; i < m.branches.size(); ++i) os << "  branch " << i << ": " << m.branches[i] << "\n";
  for (const auto& s : m.stages) os << "  stage " << s << "\n";
  return os;
}

std::vector<std::string> checkMedialAxis(const MedialAxis& m) {
  std::vector<std::string> problems;
  auto fail = [&](const std::string& what) { problems.push_back(what); };
  const int ne = static_cast<int>(m.elements.size()), np = static_cast<int>(m.branch_points.size());
  const int nb = static_cast<int>(m.branches.size()), nh = static_cast<int>(m.half_edges.size());
  const double tol = std::max(m.tolerance, 0.0) * 1e3;
  auto in = [](int i, int n) { return i >= 0 && i < n; };
  for (int i = 0; i < ne; ++i) {
    const auto& e = m.elements[i];
    if (!in(e.prev, ne) || !in(e.next, ne) || m.elements[e.prev].next != i) {
      fail("element " + std::to_string(i) + ": prev/next not a cycle");
    } else if (distance(m.elements[e.prev].end, e.start) > tol) {
      fail("element " + std::to_string(i) + ": does not start where its predecessor ends");
    }
  }
  // The branches' end points, dense: looked up from the points at random, the branches themselves
  // (144 bytes each) would miss the cache on most lookups.
  std::vector<std::array<int, 2>> ends(nb);
  for (int i = 0; i < nb; ++i) ends[i] = {m.branches[i].start, m.branches[i].end};
  for (int i = 0; i < np; ++i) {
    const auto& p = m.branch_points[i];
    if (i + kPrefetchAhead < np) {
      for (int e : m.branch_points[i + kPrefetchAhead].elements) {
        if (in(e, ne)) prefetch(&m.elements[e]);
      }
    }
    for (int e : p.elements) {
      if (!in(e, ne)) {
        fail("branch point " + std::to_string(i) + ": element index " + std::to_string(e));
      } else if (std::abs(distanceTo(m.elements[e], p.position) - p.h) > tol) {
        std::ostringstream s;
        s << "branch point " << i << ": element " << e << " at distance " << distanceTo(m.elements[e], p.position)
          << ", h " << p.h;
        fail(s.str());
      }
    }
    for (int b : p.branches) {
      if (!in(b, nb) || (ends[b][0] != i && ends[b][1] != i)) {
        fail("branch point " + std::to_string(i) + ": branch " + std::to_string(b) + " does not end here");
      }
    }
  }
  for (int i = 0; i < nb; ++i) {
    const auto& b = m.branches[i];
    if (i + kPrefetchAhead < nb) {
      const auto& ahead = m.branches[i + kPrefetchAhead];
      for (int e : {ahead.element_a, ahead.element_b}) {
        if (in(e, ne)) prefetch(&m.elements[e]);
      }
      for (int p : {ahead.start, ahead.end}) {
        if (in(p, np)) prefetch(&m.branch_points[p].h);
      }
    }
    auto name = [i] { return "branch " + std::to_string(i); };
    if (!in(b.element_a, ne) || !in(b.element_b, ne) || b.element_a >= b.element_b) {
      fail(name() + ": element indices");
      continue;
    }
    const bool closed = b.start < 0 && b.end < 0;
    if (!closed && (!in(b.start, np) || !in(b.end, np))) {
      fail(name() + ": end point indices");
      continue;
    }
    // Along a straight branch of lines and points, a foot moves linearly along its line (or stays at
    // its point), and the squares of the distances and of r are quadratics in t: agreeing at the ends
    // and the middle, they agree between. Other branches get five samples (a foot can go round an arc
    // and come back).
    const bool straight = b.curve.kind == MaCurve::Kind::Line &&
                          m.elements[b.element_a].kind != MatElement::Kind::Arc &&
                          m.elements[b.element_b].kind != MatElement::Kind::Arc;
    for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      if (straight && (s == 0.25 || s == 0.75)) continue;
      const Vec2 x = b.pointAt(s);
      const double r = b.radiusAt(s);
      const double da = distanceTo(m.elements[b.element_a], x), db = distanceTo(m.elements[b.element_b], x);
      if (std::abs(da - r) > tol || std::abs(db - r) > tol) {
        std::ostringstream os;
        os << name() << ": at s " << s << " r " << r << " but distances " << da << ", " << db;
        fail(os.str());
        break;
      }
    }
    if (closed) continue;
    const auto& ps = m.branch_points[b.start];
    const auto& pe = m.branch_points[b.end];
    // An ill-conditioned vertex is one branch point for all its computed positions (vertexSpread).
    auto off = [&](const BranchPoint& p, double s) {
      const double slack = std::max(tol, mat::vertexSpread(p.h, m.tolerance));
      return distance(p.position, b.pointAt(s)) > slack || std::abs(p.h - b.radiusAt(s)) > slack;
    };
    if (off(ps, 0)) fail(name() + ": does not start at its start point");
    if (off(pe, 1)) fail(name() + ": does not end at its end point");
  }
  for (size_t i = 1; i < m.stages.size(); ++i) {
    if (!(m.stages[i - 1].h < m.stages[i].h)) fail("stages not ascending at " + std::to_string(i));
  }
  if (static_cast<int>(m.regions.size()) != ne) fail("not one region per element");
  // next and prev inverse to each other make every boundary a cycle, and next keeping to the region
  // keeps each cycle in one: a region whose element has one half-edge has that in one cycle, which the
  // regions need not be walked round to find (a walk jumps about memory at every step).
  std::vector<int> element_edges(m.regions.size(), 0);
  for (int i = 0; i < nh; ++i) {
    const auto& h = m.half_edges[i];
    if (i + kPrefetchAhead < nh && in(m.half_edges[i + kPrefetchAhead].next, nh)) {
      prefetch(&m.half_edges[m.half_edges[i + kPrefetchAhead].next]);
    }
    auto name = [i] { return "half-edge " + std::to_string(i); };
    // prev[next[i]] == i for every i makes next one-to-one, so next[prev[i]] == i too.
    if (!in(h.next, nh) || !in(h.prev, nh) || m.half_edges[h.next].prev != i) {
      fail(name() + ": next/prev");
      continue;
    }
    if (m.half_edges[h.next].region != h.region || m.half_edges[h.next].origin != h.target) {
      fail(name() + ": next is not in the same region or does not start at its target");
    }
    if (h.kind == HalfEdge::Kind::Element) {
      if (h.twin != -1 || h.index != h.region) fail(name() + ": element half-edge of another region or with a twin");
      if (in(h.region, static_cast<int>(element_edges.size()))) ++element_edges[h.region];
    } else if (!in(h.twin, nh) || m.half_edges[h.twin].twin != i || m.half_edges[h.twin].index != h.index ||
               m.half_edges[h.twin].origin != h.target) {
      fail(name() + ": twin");
    }
  }
  for (int r = 0; r < static_cast<int>(m.regions.size()); ++r) {
    const auto& g = m.regions[r];
    if (g.element != r || !in(g.half_edge, nh) || m.half_edges[g.half_edge].kind != HalfEdge::Kind::Element ||
        m.half_edges[g.half_edge].region != r) {
      fail("region " + std::to_string(r) + ": does not start at its element's half-edge");
    } else if (element_edges[r] != 1) {
      fail("region " + std::to_string(r) + ": two element half-edges");
    }
  }
  return problems;
}

}  // namespace matmesh
