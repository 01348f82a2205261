// Curve approximation by lines and biarcs (approximate.hpp, paper 3.2): every result is checked against
// the exact curve (Nurbs::at, not the code under test) by a dense two-sided Hausdorff distance, for
// exact shared end points, for tangent continuity wherever the curve is smooth, and for its piece
// count; random curves are seeded and print their seed and control data on failure.
#include "test_util.hpp"

#include <doctest/doctest.h>
#include <matmesh/approximate.hpp>
#include <matmesh/pipeline.hpp>
#include <matmesh/validate.hpp>

#include <cstdio>
#include <random>
#include <string>

using namespace matmesh;

namespace {

double angleBetween(Vec2 a, Vec2 b) { return std::atan2(std::abs(cross(a, b)), dot(a, b)); }

// Squared distance from q to the segment [a, b] (the oracle's inner loop: no square roots).
double segmentDistance2(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 d = b - a, v = q - a;
  const double len2 = dot(d, d), f = len2 > 0 ? std::clamp(dot(v, d) / len2, 0.0, 1.0) : 0.0;
  const Vec2 e = v - f * d;
  return dot(e, e);
}

std::string describe(const Nurbs& c) {
  std::string s = "degree " + std::to_string(c.degree) + "\npoints";
  char buf[96];
  for (size_t i = 0; i < c.points.size(); ++i) {
    std::snprintf(buf, sizeof buf, " (%.17g, %.17g; w %.17g)", c.points[i].x, c.points[i].y, c.weights[i]);
    s += buf;
  }
  s += "\nknots";
  for (double k : c.knots) std::snprintf(buf, sizeof buf, " %.17g", k), s += buf;
  return s;
}

// The curve densely sampled by Nurbs::at, with a uniform grid over the segments of that polyline for
// distances from any point to the curve. The polyline is within `sagitta` of the curve; where that
// matters, distances are refined on the curve itself.
class CurveOracle {
 public:
  explicit CurveOracle(const Nurbs& c, int per_span = 1024) : curve_(c) {
    const auto br = c.spanBreaks();
    for (size_t s = 0; s + 1 < br.size(); ++s)
      for (int k = s == 0 ? 0 : 1; k <= per_span; ++k) {
        t_.push_back(br[s] + (br[s + 1] - br[s]) * k / per_span);
        p_.push_back(c.at(t_.back()));
      }
    for (size_t i = 0; i + 1 < p_.size(); ++i) {
      const Vec2 mid = c.at(0.5 * (t_[i] + t_[i + 1]));
      sagitta = std::max(sagitta, distanceToSegment(mid, p_[i], p_[i + 1]));
      box_.add(p_[i]);
    }
    box_.add(p_.back());
    const double size = std::max(box_.diagonal(), 1e-300);
    box_.min -= Vec2{0.1 * size}, box_.max += Vec2{0.1 * size};
    cell_ = box_.diagonal() / 256;
    nx_ = std::max(1, static_cast<int>(std::ceil(box_.size().x / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(box_.size().y / cell_)));
    cells_.resize(size_t(nx_) * ny_);
    for (size_t i = 0; i + 1 < p_.size(); ++i) {
      const Vec2 a = p_[i], b = p_[i + 1];
      const auto [x0, y0] = cellOf({std::min(a.x, b.x), std::min(a.y, b.y)});
      const auto [x1, y1] = cellOf({std::max(a.x, b.x), std::max(a.y, b.y)});
      for (int x = x0; x <= x1; ++x)
        for (int y = y0; y <= y1; ++y) cells_[size_t(y) * nx_ + x].push_back(i);
    }
  }

  const std::vector<Vec2>& points() const { return p_; }
  const std::vector<double>& params() const { return t_; }

  // An upper bound of the distance from q to the curve, exact to rounding where it exceeds tol: the
  // nearest polyline segment (rings of cells around q's cell until no farther cell can be nearer),
  // then Gauss-Newton projection on the curve from that segment's nearest point.
  double distance(Vec2 q, double tol) const {
    double best = std::numeric_limits<double>::infinity();  // squared until the rings are done
    size_t seg = 0;
    auto visit = [&](size_t i) {
      if (const double d = segmentDistance2(q, p_[i], p_[i + 1]); d < best) best = d, seg = i;
    };
    if (q.x < box_.min.x || q.y < box_.min.y || q.x > box_.max.x || q.y > box_.max.y) {
      for (size_t i = 0; i + 1 < p_.size(); ++i) visit(i);
    } else {
      const auto [cx, cy] = cellOf(q);
      for (int r = 0; r <= std::max(nx_, ny_); ++r) {
        for (int x = cx - r; x <= cx + r; ++x)
          for (int y = cy - r; y <= cy + r; ++y)
            if (std::max(std::abs(x - cx), std::abs(y - cy)) == r && x >= 0 && y >= 0 && x < nx_ && y < ny_)
              for (size_t i : cells_[size_t(y) * nx_ + x]) visit(i);
        if (best <= (r * cell_) * (r * cell_)) break;
      }
    }
    best = std::sqrt(best) + sagitta;
    if (best <= tol) return best;
    const double lo = t_[seg > 0 ? seg - 1 : seg], hi = t_[std::min(seg + 2, t_.size() - 1)];
    const Vec2 d = p_[seg + 1] - p_[seg];
    double t = t_[seg] + std::clamp(dot(q - p_[seg], d) / dot(d, d), 0.0, 1.0) * (t_[seg + 1] - t_[seg]);
    for (int it = 0; it < 8; ++it) {
      const Vec2 c = curve_.at(t), dc = curve_.derivative(t);
      best = std::min(best, matmesh::distance(q, c));
      if (!(dot(dc, dc) > 0)) break;
      t = std::clamp(t + dot(q - c, dc) / dot(dc, dc), lo, hi);
    }
    return std::min(best, matmesh::distance(q, curve_.at(t)));
  }

  // Whether the curve has a corner at q, a point of it, at the scale of the tolerance: its tangent
  // jumps there (a knot, a cusp), or it turns by more than 0.15 rad within 0.3 tol of q (a turn too
  // tight to follow with arcs, which the approximation may cut).
  bool cornerAt(Vec2 q, double tol) const {
    size_t j = 0;
    for (size_t i = 0; i < p_.size(); ++i)
      if (dot(q - p_[i], q - p_[i]) < dot(q - p_[j], q - p_[j])) j = i;
    double lo = t_[j > 0 ? j - 1 : j], hi = t_[j + 1 < t_.size() ? j + 1 : j];
    for (int it = 0; it < 100 && hi > lo; ++it) {
      const double m1 = hi - 0.618 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
      if (matmesh::distance(q, curve_.at(m1)) < matmesh::distance(q, curve_.at(m2)))
        hi = m2;
      else
        lo = m1;
    }
    const double t = 0.5 * (lo + hi), h = 1e-7 * (curve_.t1() - curve_.t0());
    const Vec2 a = curve_.derivative(std::max(curve_.t0(), t - h)),
               b = curve_.derivative(std::min(curve_.t1(), t + h));
    if (norm(a) == 0 || norm(b) == 0 || angleBetween(a, b) > 1e-4) return true;
    size_t first = j > 0 ? j - 1 : j, last = std::min(j + 1, p_.size() - 1);
    while (first > 0 && matmesh::distance(p_[first - 1], q) <= 0.3 * tol) --first;
    while (last + 1 < p_.size() && matmesh::distance(p_[last + 1], q) <= 0.3 * tol) ++last;
    double turn = 0;
    for (size_t i = first; i + 2 <= last; ++i) turn += angleBetween(p_[i + 1] - p_[i], p_[i + 2] - p_[i + 1]);
    return turn > 0.15;
  }

  double sagitta = 0;

 private:
  std::pair<int, int> cellOf(Vec2 p) const {
    return {std::clamp(static_cast<int>((p.x - box_.min.x) / cell_), 0, nx_ - 1),
            std::clamp(static_cast<int>((p.y - box_.min.y) / cell_), 0, ny_ - 1)};
  }

  const Nurbs& curve_;
  std::vector<double> t_;
  std::vector<Vec2> p_;
  Box box_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<size_t>> cells_;
};

// Two-sided Hausdorff distance between the curve and the pieces, by dense sampling of both.
double hausdorff(const CurveOracle& oracle, const std::vector<Element>& pieces, double tol) {
  double h = 0;
  size_t last = 0;
  for (Vec2 p : oracle.points()) {
    // The piece nearest to the previous sample, or one next to it, is usually nearest again; when it is
    // within the tolerance the others need not be asked (this can only overestimate the distance).
    double d = std::numeric_limits<double>::infinity();
    const size_t near = last;
    for (size_t i = near > 0 ? near - 1 : 0; i <= std::min(near + 1, pieces.size() - 1); ++i)
      if (const double di = distanceTo(pieces[i], p); di < d) d = di, last = i;
    if (d > tol)
      for (size_t i = 0; i < pieces.size(); ++i)
        if (const double di = distanceTo(pieces[i], p); di < d) d = di, last = i;
    h = std::max(h, d);
  }
  for (const Element& e : pieces)
    for (int k = 0; k <= 64; ++k) h = std::max(h, oracle.distance(pointAt(e, k / 64.0), tol));
  return h;
}

// Segments a polyline needs to stay within tol of the curve (chord sagitta κ ds² / 8 <= tol).
double polylineCount(const CurveOracle& oracle, double tol) {
  const auto& p = oracle.points();
  double n = 0;
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec2 a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    n += std::sqrt(angleBetween(a, b) * 0.5 * (norm(a) + norm(b)) / (8 * tol));
  }
  return n;
}

struct Report {
  size_t pieces = 0;
  double hausdorff = 0, polyline = 0;
};

// Every property the contract names, for one curve at one absolute tolerance.
Report checkApproximation(const Nurbs& c, double tol) {
  INFO(describe(c));
  CAPTURE(tol);
  const std::vector<Element> pieces = approximateCurve(c, tol);
  REQUIRE(!pieces.empty());
  CHECK(startPoint(pieces.front()) == c.at(c.t0()));
  CHECK(endPoint(pieces.back()) == c.at(c.t1()));
  const CurveOracle oracle(c);
  for (size_t i = 0; i < pieces.size(); ++i) {
    CAPTURE(i);
    REQUIRE(kindOf(pieces[i]) != ElementKind::Curve);
    if (const auto* a = std::get_if<Arc>(&pieces[i])) {
      REQUIRE(std::isfinite(a->radius));
      CHECK(distance(a->start, a->center) == doctest::Approx(a->radius).epsilon(1e-9));
      CHECK(!a->isFullCircle());
    }
    if (i + 1 == pieces.size()) continue;
    CHECK(endPoint(pieces[i]) == startPoint(pieces[i + 1]));
    // Joints where the curve is smooth are tangent-continuous.
    const double kink = angleBetween(tangentAt(pieces[i], 1.0), tangentAt(pieces[i + 1], 0.0));
    if (kink > 1e-6) {
      CAPTURE(kink);
      CHECK(oracle.cornerAt(endPoint(pieces[i]), tol));
    }
  }
  Report r{pieces.size(), hausdorff(oracle, pieces, tol), polylineCount(oracle, tol)};
  CAPTURE(r.hausdorff / tol);
  CHECK(r.hausdorff <= tol * 1.001);
  return r;
}

Vec2 randomPoint(std::mt19937& rng, double r = 1) {
  std::uniform_real_distribution<double> u(-r, r);
  return {u(rng), u(rng)};
}

// Tolerance 10^[-6, -2] of the control polygon's diagonal.
double randomTolerance(std::mt19937& rng, const Nurbs& c) {
  Box b;
  for (Vec2 p : c.points) b.add(p);
  return std::pow(10.0, std::uniform_real_distribution<double>(-6, -2)(rng)) * b.diagonal();
}

// A clamped B-spline of `degree` with n control points and random interior knots, some repeated up to
// the degree (corners where the control polygon bends there).
Nurbs randomSpline(std::mt19937& rng, int degree, int n, bool rational) {
  Nurbs c;
  c.degree = degree;
  for (int i = 0; i < n; ++i) c.points.push_back(randomPoint(rng));
  std::uniform_real_distribution<double> w(0.2, 5), u(0.05, 0.95);
  for (int i = 0; i < n; ++i) c.weights.push_back(rational ? w(rng) : 1.0);
  std::vector<double> interior;
  while (static_cast<int>(interior.size()) < n - degree - 1) {
    const double k = u(rng);
    const int room = n - degree - 1 - static_cast<int>(interior.size());
    const int mult = std::min(room, std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? degree : 1);
    interior.insert(interior.end(), mult, k);
  }
  std::sort(interior.begin(), interior.end());
  c.knots.assign(degree + 1, 0.0);
  c.knots.insert(c.knots.end(), interior.begin(), interior.end());
  c.knots.insert(c.knots.end(), degree + 1, 1.0);
  REQUIRE(c.check().empty());
  return c;
}

// Runs `count` random curves from `make`, each at a random tolerance, and checks piece counts against
// a polyline's: the G1 arcs may need more pieces only where they must follow a turn that the polyline
// cuts (near-cusp tips smaller than the tolerance).
template <class Make>
void randomCurves(const std::string& kind, unsigned seed0, int count, Make make) {
  double ratio = 0;
  for (int k = 0; k < count; ++k) {
    const unsigned seed = seed0 + k;
    CAPTURE(kind);
    CAPTURE(seed);
    std::mt19937 rng(seed);
    const Nurbs c = make(rng);
    const double tol = randomTolerance(rng, c);
    const Report r = checkApproximation(c, tol);
    CHECK(double(r.pieces) <= 0.6 * r.polyline + 12 * c.spanBreaks().size());
    ratio += r.pieces / (r.polyline + 1);
  }
  MESSAGE(kind << ": " << count << " curves, pieces per polyline segment " << ratio / count);
}

Nurbs quarterCircleBezier() {
  const double k = 0.5522847498;
  return Nurbs::bezier({{1, 0}, {1, k}, {k, 1}, {0, 1}});
}

}  // namespace

TEST_CASE("approximate: a quarter circle Bezier at 1e-5 needs a fifth of a polyline's pieces, or fewer") {
  const double tol = 1e-5;  // of the radius, the smaller reading of "its size"
  const auto pieces = approximateCurve(quarterCircleBezier(), tol);
  // A chord of angle θ on the unit circle has sagitta 1 - cos(θ/2).
  const int polyline = static_cast<int>(std::ceil(kPi / 2 / (2 * std::acos(1 - tol))));
  MESSAGE("quarter circle at 1e-5: " << pieces.size() << " pieces, a polyline needs " << polyline);
  CHECK(polyline == 176);
  CHECK(pieces.size() * 5 <= size_t(polyline));
  CHECK(pieces.size() <= 12);
  for (const auto& e : pieces) CHECK(kindOf(e) == ElementKind::Arc);
  checkApproximation(quarterCircleBezier(), tol);
}

TEST_CASE("approximate: exact NURBS circles and arcs become arcs of their radius") {
  const Nurbs circle = ellipticalArc({3, 4}, {2, 0}, {0, 2}, 0.3, 2 * kPi);
  const auto pieces = approximateCurve(circle, 1e-9);
  CHECK(pieces.size() == 4);
  for (const auto& e : pieces) {
    REQUIRE(kindOf(e) == ElementKind::Arc);
    const Arc& a = std::get<Arc>(e);
    CHECK(a.radius == doctest::Approx(2).epsilon(1e-12));
    CHECK(distance(a.center, {3, 4}) < 1e-12);
    CHECK(a.ccw);
  }
  checkApproximation(circle, 1e-9);
  // A clockwise 200 degree arc through arcToNurbs: three rational quadrants, three arcs.
  const Arc arc = Arc::fromAngles({-1, 2}, 0.5, 1.0, -200 * kPi / 180);
  const auto back = approximateCurve(arcToNurbs(arc), 1e-9);
  CHECK(back.size() == 3);
  for (const auto& e : back) {
    REQUIRE(kindOf(e) == ElementKind::Arc);
    CHECK(std::get<Arc>(e).radius == doctest::Approx(0.5).epsilon(1e-12));
    CHECK(!std::get<Arc>(e).ccw);
  }
  CHECK(startPoint(back.front()) == arc.start);
  CHECK(endPoint(back.back()) == arc.end);
  // One rational quadratic quarter is one arc.
  Nurbs quarter = Nurbs::bezier({{1, 0}, {1, 1}, {0, 1}});
  quarter.weights[1] = std::sqrt(0.5);
  const auto one = approximateCurve(quarter, 1e-12);
  REQUIRE(one.size() == 1);
  CHECK(std::get<Arc>(one[0]).radius == doctest::Approx(1).epsilon(1e-12));
}

TEST_CASE("approximate: collinear control points give lines, backtracking ones keep their turns") {
  const auto one = approximateCurve(Nurbs::bezier({{0, 0}, {1, 1}, {2.5, 2.5}, {3, 3}}), 1e-6);
  REQUIRE(one.size() == 1);
  CHECK(kindOf(one[0]) == ElementKind::Line);
  // Along a line forwards past the end, back, and forwards again: the turning points are cusps.
  const Nurbs back = Nurbs::bezier({{0, 0}, {3, 0}, {-1, 0}, {2, 0}});
  for (const auto& e : approximateCurve(back, 1e-6)) CHECK(kindOf(e) == ElementKind::Line);
  checkApproximation(back, 1e-6);
  // Nearly collinear and monotone (noise 1e-9): lines or nearly straight arcs, few.
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    std::vector<Vec2> p;
    for (int i = 0; i < 4; ++i) p.push_back((i + 0.3 * i * i) * Vec2{1, 0.5} + 1e-9 * randomPoint(rng));
    CAPTURE(k);
    CHECK(checkApproximation(Nurbs::bezier(p), 1e-7).pieces <= 4);
  }
}

TEST_CASE("approximate: a curve smaller than the tolerance is one line") {
  const Nurbs tiny = Nurbs::bezier({{1, 1}, {1 + 3e-7, 1 + 1e-7}, {1 + 1e-7, 1 + 2e-7}, {1 + 2e-7, 1}});
  const auto pieces = approximateCurve(tiny, 1e-6);
  REQUIRE(pieces.size() == 1);
  CHECK(std::get<Line>(pieces[0]) == Line{{1, 1}, {1 + 2e-7, 1}});
}

TEST_CASE("approximate: cusps and vanishing end derivatives") {
  // The symmetric cubic with a cusp at t = 1/2: a joint there, a corner, and G1 elsewhere.
  const Nurbs cusp = Nurbs::bezier({{0, 0}, {1, 1}, {0, 1}, {1, 0}});
  const auto pieces = approximateCurve(cusp, 1e-5);
  const Vec2 tip = cusp.at(0.5);
  bool joint_at_tip = false;
  for (size_t i = 0; i + 1 < pieces.size(); ++i) joint_at_tip |= distance(endPoint(pieces[i]), tip) < 1e-9;
  CHECK(joint_at_tip);
  checkApproximation(cusp, 1e-5);
  // Coincident first and last control points: the end tangents are the limits of the chords.
  checkApproximation(Nurbs::bezier({{0, 0}, {0, 0}, {1, 2}, {2, 0}}), 1e-5);
  checkApproximation(Nurbs::bezier({{0, 0}, {1, 2}, {2, 0}, {2, 0}}), 1e-5);
  checkApproximation(Nurbs::bezier({{0, 0}, {0, 0}, {2, 0}, {2, 0}}), 1e-5);
  // A loop: the tangent turns by more than 2π.
  checkApproximation(Nurbs::bezier({{0, 0}, {2, 2}, {-1, 2}, {1, 0}}), 1e-5);
  // A B-spline with a stretch of coincident control points stands still there.
  std::mt19937 rng(3);
  Nurbs still = randomSpline(rng, 3, 8, false);
  still.points[3] = still.points[4] = still.points[5] = still.points[6];
  checkApproximation(still, 1e-5);
}

TEST_CASE("approximate: the result does not depend on the curve's scale or position") {
  const Nurbs base = Nurbs::bezier({{0, 0}, {1, 2}, {2, -1}, {3, 1}});
  const size_t n = approximateCurve(base, 1e-5).size();
  for (double scale : {1e-9, 1e-3, 1e3, 1e9})
    for (Vec2 offset : {Vec2{0, 0}, Vec2{1e3, -2e3}}) {
      CAPTURE(scale);
      CAPTURE(offset.x);
      Nurbs c = base;
      for (Vec2& p : c.points) p = offset * scale + scale * p;
      const Report r = checkApproximation(c, 1e-5 * scale);
      CHECK(r.pieces <= n + 1);
      CHECK(r.pieces + 1 >= n);
    }
  // Far from the origin the tolerance cannot go below the coordinates' own rounding, but stays finite.
  Nurbs far = base;
  for (Vec2& p : far.points) p += Vec2{1e12, 1e12};
  const auto pieces = approximateCurve(far, 1e-9);
  CHECK(pieces.size() < 200);
  CHECK(startPoint(pieces.front()) == far.points.front());
  CHECK(endPoint(pieces.back()) == far.points.back());
}

TEST_CASE("approximate: tolerances below double precision end in a finite, best possible result") {
  // Below 1e-10 of the curve's size the tolerance is raised to that; zero, negative and NaN alike.
  const Nurbs c = Nurbs::bezier({{0, 0}, {1, 2}, {2, -1}, {3, 1}});
  const auto pieces = approximateCurve(c, 0.0);
  CHECK(pieces.size() < 5000);
  CHECK(hausdorff(CurveOracle(c, 1 << 16), pieces, 1e-9) <= 1e-9);
  for (double tol : {1e-300, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    CAPTURE(tol);
    CHECK(approximateCurve(c, tol) == pieces);
  }
}

TEST_CASE("approximate: closed curves are split and keep their area") {
  std::mt19937 rng(17);
  for (int k = 0; k < 30; ++k) {
    CAPTURE(k);
    Nurbs c = k < 10 ? Nurbs::bezier({{0, 0}, randomPoint(rng), randomPoint(rng), {0, 0}})
                     : randomSpline(rng, 2 + k % 4, 8 + k % 5, k % 2 == 1);
    c.points.back() = c.points.front();
    const double tol = randomTolerance(rng, c);
    const auto pieces = approximateCurve(c, tol);
    CHECK(pieces.size() >= 2);
    checkApproximation(c, tol);
    const Loop exact{{c}}, approx{pieces};
    CHECK(approx.maxGap() == 0);
    CHECK(std::abs(approx.signedArea() - exact.signedArea()) <= tol * exact.perimeter());
  }
}

TEST_CASE("approximate: a knot of multiplicity above the degree is a gap, bridged by a line") {
  Nurbs c;
  c.degree = 2;
  c.points = {{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}, {5, 1}};
  c.weights.assign(6, 1.0);
  c.knots = {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1};
  REQUIRE(c.check().empty());
  const auto pieces = approximateCurve(c, 1e-4);
  for (size_t i = 0; i + 1 < pieces.size(); ++i) CHECK(endPoint(pieces[i]) == startPoint(pieces[i + 1]));
  bool bridge = false;
  for (const auto& e : pieces) bridge |= e == Element{Line{{2, 0}, {3, 1}}};
  CHECK(bridge);
}

TEST_CASE("approximate: an invalid curve gives its end points' chord instead of a crash") {
  Nurbs c = Nurbs::bezier({{0, 0}, {1, 1}, {2, 0}});
  c.weights.pop_back();
  const auto pieces = approximateCurve(c, 1e-4);
  REQUIRE(pieces.size() == 1);
  CHECK(std::get<Line>(pieces[0]) == Line{{0, 0}, {2, 0}});
}

TEST_CASE("approximate: random quadratic and cubic Beziers") {
  randomCurves("quadratic", 1000, 100, [](std::mt19937& rng) {
    return Nurbs::bezier({randomPoint(rng), randomPoint(rng), randomPoint(rng)});
  });
  randomCurves("cubic", 2000, 200, [](std::mt19937& rng) {
    return Nurbs::bezier({randomPoint(rng), randomPoint(rng), randomPoint(rng), randomPoint(rng)});
  });
  randomCurves("S-shaped cubic", 3000, 50, [](std::mt19937& rng) {
    return Nurbs::bezier(
        {{0, 0}, Vec2{1, 1} + randomPoint(rng, 0.5), Vec2{2, -1} + randomPoint(rng, 0.5), {3, 0}});
  });
  randomCurves("cubic near a cusp or loop", 4000, 50, [](std::mt19937& rng) {
    return Nurbs::bezier(
        {{0, 0}, Vec2{1, 1} + randomPoint(rng, 0.05), Vec2{0, 1} + randomPoint(rng, 0.05), {1, 0}});
  });
  randomCurves("nearly collinear cubic", 5000, 50, [](std::mt19937& rng) {
    std::vector<Vec2> p;
    for (int i = 0; i < 4; ++i)
      p.push_back(Vec2{std::uniform_real_distribution<double>(-1, 1)(rng), 0} + 1e-7 * randomPoint(rng));
    return Nurbs::bezier(p);
  });
}

TEST_CASE("approximate: random B-splines of degree 2 to 5 with repeated knots, polynomial and rational") {
  randomCurves("B-spline", 6000, 100, [](std::mt19937& rng) {
    const int degree = std::uniform_int_distribution<int>(2, 5)(rng);
    return randomSpline(rng, degree, std::uniform_int_distribution<int>(degree + 1, 12)(rng), false);
  });
  randomCurves("rational B-spline", 7000, 100, [](std::mt19937& rng) {
    const int degree = std::uniform_int_distribution<int>(2, 5)(rng);
    return randomSpline(rng, degree, std::uniform_int_distribution<int>(degree + 1, 12)(rng), true);
  });
}

TEST_CASE("approximate: unclamped B-splines start and end where the knot domain does") {
  randomCurves("uniform B-spline", 8000, 40, [](std::mt19937& rng) {
    Nurbs c;
    c.degree = std::uniform_int_distribution<int>(2, 4)(rng);
    const int n = std::uniform_int_distribution<int>(c.degree + 1, 10)(rng);
    for (int i = 0; i < n; ++i) c.points.push_back(randomPoint(rng)), c.weights.push_back(1.0);
    for (int i = 0; i < n + c.degree + 1; ++i) c.knots.push_back(i);
    REQUIRE(c.check().empty());
    return c;
  });
}

TEST_CASE("approximateCurves: a shape with holes keeps its lines and arcs and closes every loop exactly") {
  // Outer: a square whose top is a cubic and whose right side is an arc; holes: a NURBS circle and a
  // lens of two quadratic Beziers.
  const Arc right = Arc::fromTangent({10, 0}, {1, 0}, {10, 10});
  Loop outer{{Line{{0, 0}, {10, 0}}, right, Nurbs::bezier({{10, 10}, {7, 14}, {3, 6}, {0, 10}}),
              Line{{0, 10}, {0, 0}}}};
  Loop circle{{ellipticalArc({3, 3}, {1, 0}, {0, -1}, 0, 2 * kPi)}};
  Loop lens{{Nurbs::bezier({{6, 5}, {7, 7}, {8, 5}}), Nurbs::bezier({{8, 5}, {7, 3}, {6, 5}})}};
  const Shape shape = normalize(Shape{outer, {circle, lens}});
  const double tol = 1e-4, abs_tol = tol * shape.boundingBox().diagonal();
  const Shape out = approximateCurves(shape, tol);
  REQUIRE(out.holes.size() == 2);
  std::vector<std::pair<const Loop*, const Loop*>> loops{{&shape.outer, &out.outer}};
  for (size_t h = 0; h < 2; ++h) loops.push_back({&shape.holes[h], &out.holes[h]});
  for (auto [in, approx] : loops) {
    CHECK(approx->maxGap() == 0);
    CHECK(std::abs(approx->signedArea() - in->signedArea()) <= abs_tol * in->perimeter());
    size_t curves = 0, kept = 0;
    for (const auto& e : approx->elements) curves += kindOf(e) == ElementKind::Curve;
    CHECK(curves == 0);
    // Every line and arc of the input appears unchanged, and every curve is within the tolerance.
    for (const auto& e : in->elements) {
      if (kindOf(e) != ElementKind::Curve) {
        kept += std::find(approx->elements.begin(), approx->elements.end(), e) != approx->elements.end();
        continue;
      }
      const Nurbs& c = std::get<Nurbs>(e);
      const CurveOracle oracle(c);
      for (Vec2 p : oracle.points()) {
        double d = std::numeric_limits<double>::infinity();
        for (const auto& a : approx->elements) d = std::min(d, distanceTo(a, p));
        CHECK(d <= abs_tol);
      }
    }
    CHECK(kept == size_t(std::count_if(in->elements.begin(), in->elements.end(),
                                       [](const Element& e) { return kindOf(e) != ElementKind::Curve; })));
  }
  CHECK(std::abs(out.area() - shape.area()) <= abs_tol * shape.perimeter());
}

TEST_CASE("preparation keeps a valid shape valid: a sliver narrower than the curve tolerance is refined") {
  // A wavy sliver 3e-5 wide: arcs within 1e-4 of each wave cross the other side, the curves do not.
  Shape s;
  s.outer.elements.push_back(Nurbs::bezier({{0, 0}, {0.3, 0.3}, {0.7, -0.3}, {1, 0}}));
  s.outer.elements.push_back(Line{{1, 0}, {1, 3e-5}});
  s.outer.elements.push_back(Nurbs::bezier({{1, 3e-5}, {0.7, 3e-5 - 0.3}, {0.3, 3e-5 + 0.3}, {0, 3e-5}}));
  s.outer.elements.push_back(Line{{0, 3e-5}, {0, 0}});
  REQUIRE(validate(s).empty());
  const Shape once = approximateCurves(s, 1e-4);  // each curve approximated once at the tolerance
  CHECK(hasErrors(validate(once)));
  std::vector<Issue> issues;
  const Shape refined = pipeline::approximateValid(s, Tolerances{.curve = 1e-4}, issues);
  CHECK(issues.empty());
  CHECK(validate(refined).empty());
  CHECK(refined.outer.elements.size() > once.outer.elements.size());
}
