// Approximation of free-form curves by lines and circular arcs (approximate.hpp), paper 3.2 and its
// reference [38]: the medial axis is computed for lines, arcs and reflex vertices only, so every NURBS
// boundary curve becomes a tangent-continuous chain of biarcs (two arcs meeting with a common tangent
// that match the curve's end points and end tangents; Bolton 1975, Meek & Walton 1992).
//
// The curve is cut into rational Bezier spans by blossoming (Piegl & Tiller, The NURBS Book, ch. 5) in a
// frame centred on the control polygon and scaled by its diagonal, so every threshold below is relative
// and huge or tiny coordinates behave alike. Smooth runs of spans (between knots of multiplicity >=
// degree) are sampled adaptively in tangent angle and cut at cusps, at inflections (sign changes of
// C' x C'') and wherever they turn by more than kMaxTurn, so that each piece is convex; a turn within a
// tenth of the tolerance (a cusp, or a near-cusp's tip) is a corner, where tangent continuity is not
// owed. Pieces are covered greedily by the longest biarcs (joint at the incentre), or single arcs where
// they suffice, whose two-sided Hausdorff distance to the curve, measured on samples of both and refined
// at the local maxima, is within the tolerance. Where that search fails, pieces are cut into as many
// equal parts as the biarc's cubic error order predicts, down to a depth limit where the better of
// biarc and chord is kept.
#include <matmesh/approximate.hpp>

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>

namespace matmesh {
namespace {

using Hom = glm::dvec3;  // homogeneous point (w x, w y, w)

constexpr double kMaxTurn = 0.6 * kPi;  // a piece turning more is split first: biarcs need < π
// Pieces turn less than kMaxTurn, so an arc sweeping nearly π (a tiny loop back) means end tangents
// that do not fit the chord: no such fit.
constexpr double kMaxArcSweep = 0.9 * kPi;
constexpr double kSampleTurn = 0.2;        // analysis samples differ by at most this tangent angle...
constexpr double kSampleChord = 1.0 / 32;  // ...and this distance (local frame: curve size 1)
constexpr double kTip = 0.1;               // a turn within this share of the tolerance is a corner
constexpr double kLineSweep = 1e-7;        // flatter arcs become lines: their tangents differ by half of it
constexpr double kJoinAngle = 1e-9;  // one arc replaces a biarc only if it meets the end tangent so well
constexpr double kSafety = 0.98;     // margin for the maxima that sampling misses
constexpr double kSameParam = 1e-9;  // split parameters closer than this (in spans) are one
constexpr int kMaxDepth = 30;
constexpr size_t kMaxElements = size_t(1) << 16;

Vec2 unit(Vec2 v) {
  const double n = norm(v);
  return n > 0 ? v / n : Vec2{0.0};
}
double angleBetween(Vec2 a, Vec2 b) { return std::atan2(std::abs(cross(a, b)), dot(a, b)); }
// std::hypot (norm) is exact to the last bit but slow; the inner loops need neither.
double length(Vec2 v) { return std::sqrt(dot(v, v)); }

// Position and first two derivatives with respect to the span parameter.
struct Jet {
  Vec2 p, d, dd;
};

// Rational Bezier by de Casteljau in homogeneous form; the last two levels give the derivatives.
Jet evalBezier(const std::vector<Hom>& b, double u) {
  const int p = static_cast<int>(b.size()) - 1;
  std::array<double, 32> x, y, w;  // planar arrays: this is the innermost loop of the whole fit
  for (int i = 0; i <= p; ++i) x[i] = b[i].x, y[i] = b[i].y, w[i] = b[i].z;
  const double v = 1.0 - u;
  for (int r = 1; r <= p - 2; ++r)
    for (int i = 0; i <= p - r; ++i) {
      x[i] = v * x[i] + u * x[i + 1];
      y[i] = v * y[i] + u * y[i + 1];
      w[i] = v * w[i] + u * w[i + 1];
    }
  const Hom q0{x[0], y[0], w[0]}, q1{x[1], y[1], w[1]};
  Hom h, dh, ddh(0.0);
  if (p >= 2) {
    const Hom q2{x[2], y[2], w[2]};
    ddh = double(p) * double(p - 1) * (q0 - 2.0 * q1 + q2);
    const Hom a = v * q0 + u * q1, c = v * q1 + u * q2;
    dh = double(p) * (c - a);
    h = v * a + u * c;
  } else {
    dh = q1 - q0;
    h = v * q0 + u * q1;
  }
  const double iw = 1.0 / h.z;
  Jet j;
  j.p = Vec2{h.x, h.y} * iw;
  j.d = (Vec2{dh.x, dh.y} - dh.z * j.p) * iw;
  j.dd = (Vec2{ddh.x, ddh.y} - 2.0 * dh.z * j.d - ddh.z * j.p) * iw;
  return j;
}

// Bezier points of the knot span [U[s], U[s+1]]: blossom values f(U[s]^(p-k), U[s+1]^k), each by de
// Boor's recurrence with one argument per level (convex combinations only, so it is stable).
std::vector<Hom> bezierOfSpan(const Nurbs& c, const std::vector<Hom>& pw, size_t s) {
  const int p = c.degree;
  const auto& U = c.knots;
  std::vector<Hom> out(p + 1);
  std::array<Hom, 32> d;
  for (int k = 0; k <= p; ++k) {
    for (int j = 0; j <= p; ++j) d[j] = pw[s - p + j];
    for (int r = 1; r <= p; ++r) {
      const double u = r <= p - k ? U[s] : U[s + 1];
      for (int j = p; j >= r; --j) {
        const size_t i = s - p + j;
        const double a = (u - U[i]) / (U[i + p + 1 - r] - U[i]);
        d[j] = (1.0 - a) * d[j - 1] + a * d[j];
      }
    }
    out[k] = d[p];
  }
  double wmax = 0;  // weights scaled per span so extreme weights neither overflow nor underflow
  for (const Hom& h : out) wmax = std::max(wmax, h.z);
  for (Hom& h : out) h /= wmax;
  return out;
}

// A line (radius 0) or an arc from p0 leaving in unit direction t0, in the local frame. The arc is kept
// as its signed radius (positive counter-clockwise) and sweep, so points and distances are computed
// relative to p0 and stay exact for nearly straight arcs whose centres are far away.
struct Piece {
  Vec2 p0, p1, t0;
  double radius = 0, sweep = 0;
  bool isLine() const { return radius == 0; }
  Vec2 normal() const { return perpLeft(t0); }
  Vec2 at(double f) const {
    if (isLine()) return p0 + f * (p1 - p0);
    const double phi = f * sweep, h = std::sin(0.5 * phi);
    return p0 + radius * (std::sin(phi) * t0 + 2 * h * h * normal());
  }
  Vec2 endTangent() const {
    return isLine() ? unit(p1 - p0) : std::cos(sweep) * t0 + std::sin(sweep) * normal();
  }
  double distance(Vec2 q) const {
    const Vec2 d = q - p0, e = p1 - p0;
    if (isLine()) {
      const double f = std::clamp(dot(d, e) / dot(e, e), 0.0, 1.0);
      return length(d - f * e);
    }
    // Is q in the arc's sector? With the centre c = p0 + s n, in forms relative to p0:
    // (p0 - c) x (q - c) = s (t0 . d) and (q - c) x (p1 - c) = d x e + s t0 . (e - d).
    const Vec2 n = normal();
    const double s = radius;
    const bool after_start = dot(t0, d) >= 0;
    const bool before_end = (s > 0 ? 1 : -1) * (cross(d, e) + s * dot(t0, e - d)) >= 0;
    if (std::abs(sweep) <= kPi ? !(after_start && before_end) : !(after_start || before_end))
      return std::sqrt(std::min(dot(d, d), dot(q - p1, q - p1)));
    // | |q - c| - |s| | without cancellation: (|q - c|² - s²) / (|q - c| + |s|).
    return std::abs(dot(d, d) - 2 * s * dot(d, n)) / (length(d - s * n) + std::abs(s));
  }
};

// The same arc or line traversed from p1 to p0.
Piece reversedPiece(const Piece& e) { return {e.p1, e.p0, -e.endTangent(), -e.radius, -e.sweep}; }

// The arc from p0 with unit tangent t0 through p1, or the line when it is flatter than kLineSweep.
Piece arcThrough(Vec2 p0, Vec2 t0, Vec2 p1) {
  Piece e{p0, p1, t0};
  const Vec2 c = p1 - p0;
  const double sweep = 2 * std::atan2(cross(t0, c), dot(t0, c));
  if (std::abs(sweep) >= kLineSweep) {
    e.sweep = sweep;
    e.radius = dot(c, c) / (2 * cross(t0, c));
  }
  return e;
}

// Biarc from p0 (unit tangent t0) to p1 (t1). The joint J is the incentre of the triangle of p0, p1 and
// the tangents' intersection (Meek & Walton 1992: the joint tangent is then parallel to the chord c, so
// each arc's chord bisects its end tangents and J is where the bisectors through p0 and p1 meet). Where
// those bisectors do not meet ahead of both ends the equal-tangent-length biarc (Bolton 1975) is used:
// Q1 = p0 + a t0, Q2 = p1 - a t1, |Q2 - Q1| = 2a, J the midpoint of Q1 Q2.
std::vector<Piece> biarc(Vec2 p0, Vec2 t0, Vec2 p1, Vec2 t1) {
  const Vec2 v = p1 - p0;
  const double vv = dot(v, v);
  if (!(vv > 0)) return {};
  const Vec2 c = v / std::sqrt(vv), d0 = unit(t0 + c), d1 = unit(c + t1);
  const double den = cross(d0, d1), x = cross(v, d1) / den, y = cross(d0, v) / den;
  Vec2 j = p0 + x * d0, tj = c;
  if (!(std::abs(den) > 1e-12 && x > 0 && y > 0)) {
    const double vt = dot(v, t0 + t1), q = std::sqrt(vt * vt + 2 * (1 - dot(t0, t1)) * vv) + vt;
    if (!(q > 0)) return {};
    const double a = vv / q;  // the quadratic's positive root, in the form without cancellation
    const Vec2 q1 = p0 + a * t0, q2 = p1 - a * t1;
    j = 0.5 * (q1 + q2), tj = unit(q2 - q1);
    if (tj == Vec2{0.0}) return {};
  }
  std::vector<Piece> out;
  if (j != p0) out.push_back(arcThrough(p0, t0, j));
  if (j != p1) out.push_back(arcThrough(j, tj, p1));
  if (out.size() == 2 && out[0].isLine() && out[1].isLine()) return {Piece{p0, p1, t0}};
  return out;
}

// A point of a run with the curve's tangents on either side (different only at corners). At a corner
// (a cusp or a tip, or a knot of multiplicity >= degree) the curve need not be tangent-continuous.
struct End {
  double s;
  Vec2 p, g;  // local and global position
  Vec2 t_in, t_out;
  bool corner;
};

class Approximator {
 public:
  Approximator(int degree, std::vector<std::vector<Hom>> spans, Vec2 origin, double scale, double target,
               std::vector<Element>& out)
      : degree_(degree),
        spans_(std::move(spans)),
        origin_(origin),
        scale_(scale),
        target_(target),
        out_(out) {}

  // Approximates spans [k0, k1) (one smooth run) from global point gs to ge.
  void run(int k0, int k1, Vec2 gs, Vec2 ge) {
    k0_ = k0, k1_ = k1;
    sampleRun();
    std::vector<End> ends{end(k0, gs, k0 > 0), end(k1, ge, k1 < static_cast<int>(spans_.size()))};
    std::vector<End> nodes = splitNodes();
    ends.insert(ends.begin() + 1, nodes.begin(), nodes.end());
    for (size_t i = 0; i + 1 < ends.size(); ++i) {
      // Convex pieces that turn too far for one biarc are cut where the turning is equally shared.
      const std::vector<End> parts = splitByTurning(ends[i], ends[i + 1]);
      for (size_t k = 0; k + 1 < parts.size(); ++k) fitGreedy(parts[k], parts[k + 1]);
    }
  }

  Jet jet(double s, bool from_left) const {
    int k = std::clamp(static_cast<int>(std::floor(s)), k0_, k1_ - 1);
    if (from_left && s == k && k > k0_) --k;
    return evalBezier(spans_[k], std::clamp(s - k, 0.0, 1.0));
  }
  Vec2 global(Vec2 p) const { return origin_ + scale_ * p; }
  Vec2 spanPoint(int k, double u) const { return evalBezier(spans_[k], u).p; }

 private:
  struct Sample {
    double s;
    Vec2 p, d;
    double g;  // C' x C'': its sign is the sense of turning
  };

  Sample sample(double s, bool from_left = false) const {
    const Jet j = jet(s, from_left);
    return {s, j.p, j.d, cross(j.d, j.dd)};
  }

  // Samples of the run no more than kSampleTurn apart in tangent angle and kSampleChord in distance.
  // Where the tangent still jumps across samples closer than kTip of the tolerance the curve has a
  // corner at the tolerance's scale: a cusp, or a turn too tight to follow with meaningful arcs.
  void sampleRun() {
    samples_.clear();
    tips_.clear();
    const int base = 4 * (degree_ + 1);
    Sample prev = sample(k0_);
    for (int k = k0_; k < k1_; ++k)
      for (int i = 1; i <= base; ++i) {
        const Sample next = i == base ? sample(k + 1, true) : sample(k + double(i) / base);
        samples_.push_back(prev);
        refine(prev, next, 0);
        prev = next;
      }
    samples_.push_back(prev);
    d_scale_ = 0;
    for (const Sample& s : samples_) d_scale_ = std::max(d_scale_, norm(s.d));
    if (d_scale_ == 0) d_scale_ = 1;
  }

  void refine(const Sample& a, const Sample& b, int depth) {
    const Vec2 ta = unit(a.d), tb = unit(b.d);
    const double turn = (ta == Vec2{0.0} || tb == Vec2{0.0}) ? kPi : angleBetween(ta, tb);
    const double chord = distance(a.p, b.p);
    if (turn <= kSampleTurn && chord <= kSampleChord) return;
    const Sample m = sample(0.5 * (a.s + b.s));
    // Close ends alone do not make a tip: those of a hairpin are close while the tip sticks out.
    const double near = kTip * target_;
    if (depth >= 50 || b.s - a.s <= 1e-13 ||
        (chord <= near && distance(a.p, m.p) <= near && distance(m.p, b.p) <= near)) {
      if (turn > kSampleTurn) {
        const Sample* slowest = &a;
        for (const Sample* x : {&m, &b})
          if (norm(x->d) < norm(slowest->d)) slowest = x;
        tips_.push_back({a.s, b.s, slowest->s});
      }
      return;
    }
    refine(a, m, depth + 1);
    samples_.push_back(m);
    refine(m, b, depth + 1);
  }

  bool zeroSpeed(Vec2 d) const { return norm(d) <= 1e-12 * d_scale_; }

  // Unit tangent in the direction of travel, from the left (into s) or the right (out of s). Where
  // the speed vanishes (cusps, coincident control points) the limit is taken from a nearby parameter.
  Vec2 tangent(double s, bool from_left) const {
    const Jet j = jet(s, from_left);
    if (!zeroSpeed(j.d)) return unit(j.d);
    for (double h = 1e-8; h < 0.1; h *= 100) {
      const double s2 = std::clamp(from_left ? s - h : s + h, double(k0_), double(k1_));
      const Jet j2 = jet(s2, from_left);
      if (!zeroSpeed(j2.d)) return unit(j2.d);
    }
    const Vec2 far = jet(from_left ? k0_ : k1_, !from_left).p;
    const Vec2 t = from_left ? unit(j.p - far) : unit(far - j.p);
    return t == Vec2{0.0} ? Vec2{1.0, 0.0} : t;
  }

  End end(double s, Vec2 g, bool corner) const {
    const bool at_end = s >= k1_;
    End e{s, jet(s, at_end).p, g, tangent(s, true), tangent(s, false), corner};
    // A smooth point gets one tangent for both sides, so the joint is G1 to the last bit.
    if (!corner || s == k0_ || at_end) e.t_in = e.t_out = at_end ? e.t_in : e.t_out;
    return e;
  }
  End smoothEnd(double s) const {
    const Vec2 p = jet(s, false).p;
    return end(s, global(p), false);
  }

  // Corners and inflections inside the run, sorted, without near-duplicates or the run's ends.
  std::vector<End> splitNodes() const {
    std::vector<std::pair<double, int>> at;  // parameter, index of its tip or -1 for an inflection
    for (size_t i = 0; i < tips_.size(); ++i) at.push_back({tips_[i].at, int(i)});
    const Sample* last = nullptr;
    for (const Sample& s : samples_) {
      const double d = norm(s.d);
      if (zeroSpeed(s.d) || std::abs(s.g) <= 1e-9 * d * d * d) continue;  // straight: no sense of turning
      if (last && (last->g > 0) != (s.g > 0)) {
        const double r = inflection(last->s, s.s, last->g > 0);
        // The sense of turning flips across a tip too; the tip's corner stands for both.
        if (std::none_of(tips_.begin(), tips_.end(), [r](const Tip& t) { return t.a <= r && r <= t.b; }))
          at.push_back({r, -1});
      }
      last = &s;
    }
    std::sort(at.begin(), at.end());
    std::vector<End> nodes;
    double prev = k0_;
    for (size_t i = 0; i < at.size(); ++i) {
      auto [s, tip] = at[i];
      if (s - prev <= kSameParam || k1_ - s <= kSameParam) continue;
      // Near-coincident splits: a corner wins over an inflection next to it.
      for (; i + 1 < at.size() && at[i + 1].first - s <= kSameParam; ++i)
        tip = std::max(tip, at[i + 1].second);
      if (tip < 0) {
        nodes.push_back(smoothEnd(s));
      } else {
        // The corner between the tangents arriving at and leaving the tip, at its slowest sample (the
        // cusp itself, where the speed vanishes).
        const Tip& t = tips_[tip];
        const Vec2 p = jet(s, false).p;
        nodes.push_back(End{s, p, global(p), tangent(t.a, true), tangent(t.b, false), true});
      }
      prev = s;
    }
    return nodes;
  }

  // Root of C' x C'' between a and b, where it has sign `positive` at a, by bisection.
  double inflection(double a, double b, bool positive) const {
    for (int it = 0; it < 60 && b - a > 1e-13; ++it) {
      const double m = 0.5 * (a + b);
      const double g = sample(m).g;
      if (g == 0) return m;
      ((g > 0) == positive ? a : b) = m;
    }
    return 0.5 * (a + b);
  }

  std::vector<End> splitByTurning(const End& a, const End& b) const {
    std::vector<double> s{a.s}, turn{0.0};
    Vec2 t = a.t_out;
    auto add = [&](double at, Vec2 next) {
      if (next == Vec2{0.0}) return;
      s.push_back(at);
      turn.push_back(turn.back() + angleBetween(t, next));
      t = next;
    };
    const auto lo = std::upper_bound(samples_.begin(), samples_.end(), a.s,
                                     [](double v, const Sample& x) { return v < x.s; });
    for (auto it = lo; it != samples_.end() && it->s < b.s; ++it) add(it->s, unit(it->d));
    add(b.s, b.t_in);
    const int n = static_cast<int>(std::ceil(turn.back() / kMaxTurn - 1e-9));
    std::vector<End> parts{a};
    for (int k = 1; k < n; ++k) {
      const double want = turn.back() * k / n;
      const size_t i = std::lower_bound(turn.begin(), turn.end(), want) - turn.begin();
      const double f = (want - turn[i - 1]) / (turn[i] - turn[i - 1]);
      parts.push_back(smoothEnd(s[i - 1] + f * (s[i] - s[i - 1])));
    }
    parts.push_back(b);
    return parts;
  }

  struct CurvePoint {
    double s;
    Vec2 p, d;
  };

  // Two-sided Hausdorff distance between the curve on [a, b] (its samples in `cp`) and the pieces, or
  // a lower bound of it above `target_` as soon as that is certain: a failed fit needs no precision.
  double error(const std::vector<CurvePoint>& cp, const std::vector<Piece>& pieces) const {
    auto toPieces = [&](Vec2 q) {
      double d = std::numeric_limits<double>::infinity();
      for (const Piece& e : pieces) d = std::min(d, e.distance(q));
      return d;
    };
    std::vector<double> dc(cp.size());
    for (size_t i = 0; i < cp.size(); ++i) dc[i] = toPieces(cp[i].p);
    if (const double top = *std::max_element(dc.begin(), dc.end()); !(top <= target_)) return top;
    auto param = [&](size_t i) { return cp[i].s; };
    auto at = [&](size_t, double s) { return toPieces(jet(s, false).p); };
    double worst = refineMaxima(dc, param, at);
    const int m = 16;
    std::vector<double> dp(m + 1);
    std::vector<Foot> foot(m + 1);
    for (const Piece& e : pieces) {
      for (int k = 0; k <= m; ++k) {
        foot[k] = nearestSample(cp, e.at(double(k) / m));
        dp[k] = foot[k].d;
        if (!(worst <= target_)) return worst;
        worst = std::max(worst, dp[k]);
      }
      // Between the pieces' samples the nearest curve point lies between their feet.
      auto between = [&](size_t k, double f) {
        const double lo = foot[k > 0 ? k - 1 : k].c.s, hi = foot[k < size_t(m) ? k + 1 : k].c.s;
        return project(e.at(f), foot[k].c, std::min(lo, hi), std::max(lo, hi)).d;
      };
      auto fraction = [](size_t k) { return double(k) / m; };
      worst = std::max(worst, refineMaxima(dp, fraction, between));
    }
    return worst;
  }

  // The maximum of sampled values v_i = f(x_i), each local maximum above 70 % of it refined by golden
  // section between its neighbours (the error lobes of a biarc are smooth and few).
  template <class X, class F>
  double refineMaxima(const std::vector<double>& v, X x, F f) const {
    const double top = *std::max_element(v.begin(), v.end());
    double worst = top;
    if (!std::isfinite(top)) return top;
    const double g = 0.6180339887498949;
    for (size_t i = 0; i < v.size(); ++i) {
      if (v[i] < 0.7 * top || (i > 0 && v[i - 1] > v[i]) || (i + 1 < v.size() && v[i + 1] > v[i])) continue;
      double lo = x(i > 0 ? i - 1 : i), hi = x(i + 1 < v.size() ? i + 1 : i);
      double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo), f1 = f(i, m1), f2 = f(i, m2);
      for (int it = 0; it < 12; ++it) {
        if (f1 > f2)
          hi = m2, m2 = m1, f2 = f1, m1 = hi - g * (hi - lo), f1 = f(i, m1);
        else
          lo = m1, m1 = m2, f1 = f2, m2 = lo + g * (hi - lo), f2 = f(i, m2);
      }
      worst = std::max({worst, f1, f2});
    }
    return worst;
  }

  struct Foot {
    double d;      // distance to a curve point
    CurvePoint c;  // that point
  };

  // Distance from q to the curve near its samples: the nearest sample, then projection between its
  // neighbours.
  Foot nearestSample(const std::vector<CurvePoint>& cp, Vec2 q) const {
    size_t j = 0;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < cp.size(); ++i) {
      const double dd = dot(cp[i].p - q, cp[i].p - q);
      if (dd < best) best = dd, j = i;
    }
    return project(q, cp[j], cp[j > 0 ? j - 1 : j].s, cp[j + 1 < cp.size() ? j + 1 : j].s);
  }

  // Gauss-Newton steps on (C(s) - q) . C'(s) = 0 from c, kept in [lo, hi], until a step would move the
  // foot by less than 1 % of the tolerance (changing the distance by far less). Every candidate is a
  // curve point, so the distance never underestimates the distance to the curve.
  Foot project(Vec2 q, CurvePoint c, double lo, double hi) const {
    Foot best{length(q - c.p), c};
    for (int it = 0; it < 4; ++it) {
      const double dd = dot(c.d, c.d);
      if (!(dd > 0)) break;
      const double next = std::clamp(c.s + dot(q - c.p, c.d) / dd, lo, hi);
      if (std::abs(next - c.s) * std::sqrt(dd) <= 1e-2 * target_) break;
      const Jet j = jet(next, false);
      c = {next, j.p, j.d};
      const double d = length(q - c.p);
      if (d < best.d)
        best = {d, c};
      else if (d > best.d * (1 + 1e-9))
        break;  // diverging: keep the best so far
    }
    return best;
  }

  // The best fit of [a, b], its error, and the curve's samples it was measured on.
  struct Fit {
    std::vector<Piece> pieces;
    double error = std::numeric_limits<double>::infinity();
    std::vector<CurvePoint> cp;
  };

  Fit tryFit(const End& a, const End& b) const {
    Fit fit;
    const int n = std::max(1, static_cast<int>(std::ceil(b.s - a.s)));
    const int count = 8 * (degree_ + 1) * n;
    auto& cp = fit.cp;
    cp.push_back({a.s, a.p, jet(a.s, false).d});
    // Uniform samples merged with the run's adaptive ones, which follow sharp bends and fast stretches.
    auto it = std::upper_bound(samples_.begin(), samples_.end(), a.s,
                               [](double v, const Sample& x) { return v < x.s; });
    const double gap = 1e-6 * (b.s - a.s) / count;  // closer samples would pin the projection's bracket
    for (int i = 1; i <= count; ++i) {
      const double s = i == count ? b.s : a.s + (b.s - a.s) * i / count;
      for (; it != samples_.end() && it->s <= s; ++it)
        if (it->s > cp.back().s + gap && it->s < s - gap) cp.push_back({it->s, it->p, it->d});
      const Jet j = jet(s, i == count);
      cp.push_back({s, i == count ? b.p : j.p, j.d});
    }
    // One element where it can be tangent-continuous at both ends: the arc (or line) the curve is, or
    // at a corner, whose tangent is free, the arc tangent at the other end or the chord.
    std::vector<std::vector<Piece>> candidates;
    if (a.p != b.p) {
      const Piece from_a = arcThrough(a.p, a.t_out, b.p), to_b = reversedPiece(arcThrough(b.p, -b.t_in, a.p));
      if (b.corner || angleBetween(from_a.endTangent(), b.t_in) <= kJoinAngle) candidates.push_back({from_a});
      if (a.corner && !b.corner) candidates.push_back({to_b});
      if (a.corner && b.corner) candidates.push_back({Piece{a.p, b.p, unit(b.p - a.p)}});
    }
    candidates.push_back(biarc(a.p, a.t_out, b.p, b.t_in));
    for (auto& c : candidates) {
      if (c.empty() ||
          std::any_of(c.begin(), c.end(), [](const Piece& e) { return std::abs(e.sweep) > kMaxArcSweep; }))
        continue;
      const double e = error(cp, c);
      if (e < fit.error) fit.error = e, fit.pieces = std::move(c);
      if (fit.error <= target_) break;
    }
    return fit;
  }

  // Fewest pieces: from a, the longest prefix one fit covers, then on from its end. The first guess is
  // the previous piece's length; each measured error corrects it by the biarc's cubic error order
  // (error ~ length³), so a few fits find the prefix. Where that fails the recursive subdivision
  // takes the rest.
  void fitGreedy(End a, const End& b) {
    if (a.corner && b.corner && extent(tryFit(a, b).cp, a.p) <= target_) return emit({}, a.g, b.g);
    double guess = b.s - a.s;
    while (out_.size() < kMaxElements) {
      double lo = a.s, hi = b.s, err_lo = 0, err_hi = 0, c = std::min(b.s, a.s + guess);
      bool hi_failed = false;
      Fit best;
      End best_end = a;
      for (int it = 0; it < 8; ++it) {
        const End e = c == b.s ? b : smoothEnd(c);
        Fit f = tryFit(a, e);
        if (f.error <= target_) {
          if (c == b.s) return emit(f.pieces, a.g, b.g);
          lo = c, err_lo = std::max(f.error, 1e-3 * target_), best = std::move(f), best_end = e;
          if (hi_failed && hi - lo <= 0.2 * (lo - a.s)) break;
          c = std::min(b.s, a.s + (lo - a.s) * std::max(1.2, 0.97 * std::cbrt(target_ / err_lo)));
        } else {
          hi = c, err_hi = f.error, hi_failed = true;
          c = std::isfinite(err_hi) ? a.s + (hi - a.s) * std::cbrt(0.9 * target_ / err_hi) : 0.5 * (lo + hi);
        }
        if (hi_failed) c = std::clamp(c, lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo));
      }
      if (best_end.s == a.s) break;
      emit(best.pieces, a.g, best_end.g);
      guess = best_end.s - a.s;
      a = best_end;
    }
    fit(a, b, 1);
  }

  void fit(const End& a, const End& b, int depth) {
    Fit f = tryFit(a, b);
    // A stretch within the tolerance of its start between two corners is its chord; next to one
    // corner, where the curve need not be tangent-continuous, it is when no biarc covers it.
    const bool near_corner = a.corner || b.corner || a.p == b.p;
    if (((a.corner && b.corner) || (near_corner && !(f.error <= target_))) && extent(f.cp, a.p) <= target_)
      return emit({}, a.g, b.g);
    if (f.error <= target_) return emit(f.pieces, a.g, b.g);
    if (depth >= kMaxDepth || out_.size() >= kMaxElements) {
      // No budget left: the better of the fit and the chord, whatever its error.
      const std::vector<Piece> chord{Piece{a.p, b.p, unit(b.p - a.p)}};
      return emit(f.pieces.empty() || error(f.cp, chord) < f.error ? chord : f.pieces, a.g, b.g);
    }
    // The biarc error shrinks with the cube of the piece's size.
    const int parts = std::isfinite(f.error)
                          ? std::clamp(static_cast<int>(std::ceil(std::cbrt(f.error / target_))), 2, 16)
                          : 2;
    End from = a;
    for (int k = 1; k <= parts; ++k) {
      const End to = k == parts ? b : smoothEnd(a.s + (b.s - a.s) * k / parts);
      fit(from, to, depth + 1);
      from = to;
    }
  }

  static double extent(const std::vector<CurvePoint>& cp, Vec2 from) {
    double e = 0;
    for (const CurvePoint& c : cp) e = std::max(e, distance(c.p, from));
    return e;
  }

  void emit(const std::vector<Piece>& pieces, Vec2 g0, Vec2 g1) {
    if (pieces.empty() && g0 != g1) out_.push_back(Line{g0, g1});
    Vec2 from = g0;
    for (size_t i = 0; i < pieces.size(); ++i) {
      const Vec2 to = i + 1 == pieces.size() ? g1 : global(pieces[i].p1);
      if (from == to) continue;  // rounded away in the global frame
      const Arc arc = pieces[i].isLine() ? Arc{} : Arc::fromTangent(from, pieces[i].t0, to);
      // A chord rounded to nearly nothing in the global frame can leave no finite circle: a line then.
      if (pieces[i].isLine() || !std::isfinite(arc.radius))
        out_.push_back(Line{from, to});
      else
        out_.push_back(arc);
      from = to;
    }
  }

  int degree_;
  std::vector<std::vector<Hom>> spans_;
  Vec2 origin_;
  double scale_, target_;
  std::vector<Element>& out_;
  int k0_ = 0, k1_ = 0;
  std::vector<Sample> samples_;
  struct Tip {
    double a, b, at;  // samples across which the tangent jumps, and where it is slowest
  };
  std::vector<Tip> tips_;
  double d_scale_ = 1;
};

}  // namespace

std::vector<Element> approximateCurve(const Nurbs& curve, double tolerance) {
  if (!curve.check().empty()) {
    if (curve.points.empty()) return {};
    return {Line{curve.points.front(), curve.points.back()}};
  }
  const Vec2 start = curve.at(curve.t0()), end = curve.at(curve.t1());
  Box box;
  double magnitude = 0;
  for (Vec2 p : curve.points) box.add(p), magnitude = std::max({magnitude, std::abs(p.x), std::abs(p.y)});
  const double scale = box.diagonal();
  if (!(tolerance > 0)) tolerance = 0;
  // The curve lies in its control polygon's hull: when that is within the tolerance, so is the chord.
  if (!(scale > tolerance) || !std::isfinite(scale)) return {Line{start, end}};

  const Vec2 origin = 0.5 * (box.min + box.max);
  double wmax = 0;
  for (double w : curve.weights) wmax = std::max(wmax, w);
  std::vector<Hom> pw(curve.points.size());
  for (size_t i = 0; i < pw.size(); ++i) {
    const double w = curve.weights[i] / wmax;
    const Vec2 q = (curve.points[i] - origin) / scale;
    pw[i] = Hom(w * q.x, w * q.y, w);
  }
  const size_t p = curve.degree;
  std::vector<std::vector<Hom>> spans;
  std::vector<size_t> knot_index;  // knot span index of each Bezier span
  for (size_t s = p; s < curve.points.size(); ++s)
    if (curve.knots[s] < curve.knots[s + 1])
      spans.push_back(bezierOfSpan(curve, pw, s)), knot_index.push_back(s);

  // Rounding of the local frame and of the curve's own coordinates bounds what any tolerance can mean.
  // Below 1e-10 of the curve's size biarcs (whose count grows as tolerance^(-1/3)) get too many.
  const double floor = 1e-10 + 4e-16 * magnitude / scale;
  std::vector<Element> out;
  const size_t count = spans.size();
  Approximator fit(curve.degree, std::move(spans), origin, scale,
                   kSafety * std::max(tolerance / scale, floor), out);
  // Runs of spans joined with at least C1 continuity (knot multiplicity below the degree); a knot of
  // multiplicity above the degree is a gap in the curve itself, bridged by a line.
  int k0 = 0;
  Vec2 from = start;
  for (size_t k = 1; k <= count; ++k) {
    size_t mult = 0;
    if (k < count) {
      const double u = curve.knots[knot_index[k]];
      mult = std::count(curve.knots.begin(), curve.knots.end(), u);
      if (mult < p) continue;
    }
    const Vec2 left = k == count ? end : fit.global(fit.spanPoint(static_cast<int>(k) - 1, 1.0));
    fit.run(k0, static_cast<int>(k), from, left);
    from = left;
    if (mult > p) {
      from = fit.global(fit.spanPoint(static_cast<int>(k), 0.0));
      if (from != left) out.push_back(Line{left, from});
    }
    k0 = static_cast<int>(k);
  }
  return out;
}

Shape approximateCurves(const Shape& shape, double tolerance) {
  const double absolute = tolerance * shape.boundingBox().diagonal();
  auto loop = [&](const Loop& l) {
    Loop r;
    for (const Element& e : l.elements) {
      if (const auto* c = std::get_if<Nurbs>(&e)) {
        const auto pieces = approximateCurve(*c, absolute);
        r.elements.insert(r.elements.end(), pieces.begin(), pieces.end());
      } else {
        r.elements.push_back(e);
      }
    }
    return r;
  };
  Shape out;
  out.outer = loop(shape.outer);
  for (const Loop& h : shape.holes) out.holes.push_back(loop(h));
  return out;
}

}  // namespace matmesh
