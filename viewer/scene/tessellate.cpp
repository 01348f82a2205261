// Display tessellation of lines, arcs and curves (tessellate.hpp), through the core's pointAt only.
#include "scene/tessellate.hpp"

#include <algorithm>
#include <cmath>

namespace matmesh::viewer {
namespace {

void push(std::vector<Vec2>& out, Vec2 p) {
  if (out.empty() || out.back() != p) out.push_back(p);
}

// Adds the points of (t0, t1] of a smooth piece, halving while the piece deviates from its chord.
void bisect(std::vector<Vec2>& out, const Element& e, double t0, Vec2 p0, double t1, Vec2 p1, double tol,
            int depth) {
  const double tm = 0.5 * (t0 + t1);
  const Vec2 pm = pointAt(e, tm);
  const Vec2 q1 = pointAt(e, 0.5 * (t0 + tm)), q3 = pointAt(e, 0.5 * (tm + t1));
  const double dev =
      std::max({distanceToSegment(pm, p0, p1), distanceToSegment(q1, p0, p1), distanceToSegment(q3, p0, p1)});
  if (depth <= 0 || dev <= tol) {
    push(out, p1);
    return;
  }
  bisect(out, e, t0, p0, tm, pm, tol, depth - 1);
  bisect(out, e, tm, pm, t1, p1, tol, depth - 1);
}

}  // namespace

void appendTessellation(std::vector<Vec2>& out, const Element& e, double tolerance) {
  push(out, startPoint(e));
  switch (kindOf(e)) {
    case ElementKind::Line:
      break;
    case ElementKind::Arc: {
      const Arc& a = std::get<Arc>(e);
      // A chord of angle θ has sagitta r(1 - cos(θ/2)); keep it below the tolerance.
      const double ratio = std::clamp(1.0 - tolerance / std::max(a.radius, 1e-300), -1.0, 1.0);
      const double step = 2.0 * std::acos(ratio);
      const double pieces = step > 0 ? std::ceil(std::abs(a.sweep()) / step) : kMaxTessellationPoints;
      const int n = static_cast<int>(std::clamp(pieces, 2.0, double(kMaxTessellationPoints)));
      for (int i = 1; i < n; ++i) push(out, pointAt(e, double(i) / n));
      break;
    }
    case ElementKind::Curve: {
      const Nurbs& c = std::get<Nurbs>(e);
      const double span = c.t1() - c.t0();
      const auto breaks = c.spanBreaks();
      // Four quarters per span first (a high-degree span can wiggle between three test points), then
      // 2^10 pieces per quarter at most: 4096 per span, within kMaxTessellationPoints.
      for (size_t s = 0; s + 1 < breaks.size(); ++s) {
        const double a = (breaks[s] - c.t0()) / span, b = (breaks[s + 1] - c.t0()) / span;
        for (int q = 0; q < 4; ++q) {
          const double t0 = a + (b - a) * q / 4, t1 = a + (b - a) * (q + 1) / 4;
          bisect(out, e, t0, pointAt(e, t0), t1, pointAt(e, t1), tolerance, 10);
        }
      }
      break;
    }
  }
  push(out, endPoint(e));
}

std::vector<Vec2> tessellate(const Element& e, double tolerance) {
  std::vector<Vec2> out;
  appendTessellation(out, e, tolerance);
  return out;
}

}  // namespace matmesh::viewer
