// Sampling of the medial axis's exact curves (mat_sample.hpp): branches (conic pieces, Gursoy &
// Patrikalakis 3.1-3.2) and arcs are sampled adaptively, by bisecting their parameter range where a chord
// strays from the curve; the end samples of a branch are its branch points themselves so that the
// polylines meeting at one branch point meet exactly, and a Voronoi region's boundary (3.3, 3.4) is its
// element followed by the branches of its half-edge cycle.
#include <matmesh/mat_sample.hpp>

#include <algorithm>

namespace matmesh {
namespace {

constexpr int kInitialPieces = 8;  // uniform pieces before bisection, so no bulge hides between samples
constexpr int kMaxDepth = 16;
constexpr double kMinTolerance = 1e-9;  // relative to the diagonal: keeps the sample count bounded

// Appends to `ts` the parameters after ta up to tb at which f is sampled; the midpoint test is made
// against half the tolerance because a conic's largest chord deviation need not be at the midpoint.
template <class F>
void refine(const F& f, double ta, Vec2 pa, double tb, Vec2 pb, double tol, int depth,
            std::vector<double>& ts) {
  const double tm = 0.5 * (ta + tb);
  const Vec2 pm = f(tm);
  if (depth < kMaxDepth && distanceToSegment(pm, pa, pb) > 0.5 * tol) {
    refine(f, ta, pa, tm, pm, tol, depth + 1, ts);
    refine(f, tm, pm, tb, pb, tol, depth + 1, ts);
  } else {
    ts.push_back(tb);
  }
}

template <class F>
std::vector<double> sampleParams(const F& f, double t0, double t1, double tol) {
  std::vector<double> ts{t0};
  for (int i = 0; i < kInitialPieces; ++i) {
    const double ta = t0 + (t1 - t0) * i / kInitialPieces;
    const double tb = i + 1 == kInitialPieces ? t1 : t0 + (t1 - t0) * (i + 1) / kInitialPieces;
    refine(f, ta, f(ta), tb, f(tb), tol, 0, ts);
  }
  return ts;
}

Arc toArc(const MatElement& e) { return Arc{e.center, e.radius, e.start, e.end, e.ccw}; }

// sampleBranch and sampleRegion with the tolerance already bounded below.
std::vector<glm::dvec3> branchSamples(const MedialAxis& axis, int branch, double tolerance) {
  const MaBranch& b = axis.branches.at(branch);
  std::vector<double> ts{b.t0, b.t1};
  if (b.curve.kind != MaCurve::Kind::Line)
    ts = sampleParams([&](double t) { return b.at(t); }, b.t0, b.t1, tolerance);
  std::vector<glm::dvec3> out;
  out.reserve(ts.size());
  for (double t : ts) {
    const Vec2 p = b.at(t);
    out.push_back({p.x, p.y, b.radius(t)});
  }
  auto snap = [&](glm::dvec3& s, int point) {
    if (point < 0) return;
    const BranchPoint& bp = axis.branch_points.at(point);
    s = {bp.position.x, bp.position.y, bp.h};
  };
  snap(out.front(), b.start);
  snap(out.back(), b.end);
  return out;
}

std::vector<Vec2> regionPolygon(const MedialAxis& axis, int region, double tolerance) {
  std::vector<Vec2> out;
  // Consecutive pieces share their end points, up to the axis's own tolerance.
  auto add = [&](Vec2 p) {
    if (out.empty() || distance(out.back(), p) > axis.tolerance) out.push_back(p);
  };
  const int first = axis.regions.at(region).half_edge;
  int h = first;
  size_t steps = 0;
  do {
    const HalfEdge& he = axis.half_edges.at(h);
    if (he.kind == HalfEdge::Kind::Element) {
      const MatElement& e = axis.elements.at(he.index);
      if (e.kind == MatElement::Kind::Arc) {
        const Arc a = toArc(e);
        for (double t : sampleParams([&](double s) { return a.at(s); }, 0.0, 1.0, tolerance)) add(a.at(t));
      } else {
        add(e.start);
        add(e.end);
      }
    } else {
      auto s = branchSamples(axis, he.index, tolerance);
      if (he.reversed) std::reverse(s.begin(), s.end());
      for (const auto& p : s) add({p.x, p.y});
    }
    h = he.next;
  } while (h != first && h >= 0 && ++steps < axis.half_edges.size());
  if (out.size() > 1 && distance(out.front(), out.back()) <= axis.tolerance) out.pop_back();
  return out;
}

// The axis's own tolerance (no walk over its elements: a viewer samples every branch of a big axis),
// or for an axis without one, kMinTolerance of its diagonal.
double minTolerance(const MedialAxis& axis) {
  return axis.tolerance > 0 ? axis.tolerance : kMinTolerance * boundingBox(axis).diagonal();
}

}  // namespace

Box boundingBox(const MedialAxis& axis) {
  Box b;
  for (const auto& e : axis.elements) {
    if (e.kind == MatElement::Kind::Arc) {
      b.add(matmesh::boundingBox(Element{toArc(e)}));
    } else {
      b.add(e.start);
      b.add(e.end);
    }
  }
  return b;
}

std::vector<glm::dvec3> sampleBranch(const MedialAxis& axis, int branch, double tolerance) {
  return branchSamples(axis, branch, std::max(tolerance, minTolerance(axis)));
}

std::vector<Vec2> sampleRegion(const MedialAxis& axis, int region, double tolerance) {
  return regionPolygon(axis, region, std::max(tolerance, minTolerance(axis)));
}

}  // namespace matmesh
