// The convex hull of two discs: the region swept by a disc whose centre moves along a segment while
// its radius changes linearly (by no more than the centre moves), and so a bound of the region swept
// by any disc of convex radius along a straight piece of a medial axis branch. Private to the core.
#pragma once

#include <matmesh/geometry.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace matmesh {

class DiscHull {
 public:
  DiscHull(Vec2 ca, double ra, Vec2 cb, double rb) : ca_(ca), cb_(cb), ra_(ra), rb_(rb) {
    const double d = distance(ca, cb);
    // One disc inside the other (or nearly so): the hull is the larger disc.
    if (!(d > std::abs(ra - rb))) {
      if (rb > ra) ca_ = cb, ra_ = rb;
      cb_ = ca_, rb_ = ra_;
      return;
    }
    // The outer tangents: unit normals n with n·(cb - ca) = ra - rb, touching at ca + ra n and
    // cb + rb n; the hull is the two discs and the quadrilateral of the four touching points.
    const Vec2 u = (cb - ca) / d, v = perpLeft(u);
    const double s = (ra - rb) / d, c = std::sqrt(std::max(1 - s * s, 0.0));
    const Vec2 np = s * u + c * v, nm = s * u - c * v;
    quad_ = {ca + ra * np, cb + rb * np, cb + rb * nm, ca + ra * nm};
    two_ = true;
  }

  bool containsPoint(Vec2 p) const {
    if (inDisc(p, ca_, ra_) || inDisc(p, cb_, rb_)) return true;
    return two_ && !separated(p, p);
  }

  /// Whether the closed segment [p, q] meets the hull.
  bool meetsSegment(Vec2 p, Vec2 q) const {
    if (distanceToSegment(ca_, p, q) <= ra_ || distanceToSegment(cb_, p, q) <= rb_) return true;
    return two_ && !separated(p, q);
  }

 private:
  static bool inDisc(Vec2 p, Vec2 c, double r) { return dot(p - c, p - c) <= r * r; }

  // Whether an axis separates the segment [p, q] from the quadrilateral: one of the quadrilateral's
  // edge normals or the segment's own (separating axes of two convex polygons).
  bool separated(Vec2 p, Vec2 q) const {
    auto apart = [&](Vec2 axis) {
      double lo = dot(quad_[0], axis), hi = lo;
      for (int i = 1; i < 4; ++i) {
        const double x = dot(quad_[i], axis);
        lo = std::min(lo, x), hi = std::max(hi, x);
      }
      const double a = dot(p, axis), b = dot(q, axis);
      return std::max(a, b) < lo || std::min(a, b) > hi;
    };
    for (int i = 0; i < 4; ++i) {
      if (apart(perpLeft(quad_[(i + 1) % 4] - quad_[i]))) return true;
    }
    return p != q && apart(perpLeft(q - p));
  }

  Vec2 ca_, cb_;
  double ra_, rb_;
  std::array<Vec2, 4> quad_{};
  bool two_ = false;
};

}  // namespace matmesh
