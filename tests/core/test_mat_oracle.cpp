// The medial axis of polygons against an independent oracle: Boost.Polygon's Voronoi diagram of the
// same integer segments, kept to the interior, without its secondary edges (the normals at vertices,
// which the paper calls Voronoi edges), clustered where it has coincident vertices. At TA = 180° both
// must have the same MA vertices (within 1e-7 of the bounding-box diagonal) and the same branch graph.
#include <doctest/doctest.h>

#include <boost/polygon/voronoi.hpp>
#include <map>
#include <matmesh/mat.hpp>
#include <matmesh/validate.hpp>
#include <set>
#include <sstream>

#include "test_util.hpp"

using namespace matmesh;
namespace bp = boost::polygon;

namespace {

struct ISeg {
  bp::point_data<long long> p0, p1;
};

}  // namespace

namespace boost::polygon {
template <>
struct geometry_concept<ISeg> {
  typedef segment_concept type;
};
template <>
struct segment_traits<ISeg> {
  typedef long long coordinate_type;
  typedef point_data<long long> point_type;
  static point_type get(const ISeg& s, direction_1d d) { return d.to_int() ? s.p1 : s.p0; }
};
}  // namespace boost::polygon

namespace {

using IPoly = std::vector<std::vector<Vec2>>;  // outer (counter-clockwise) then holes, integer coordinates

Shape toShape(const IPoly& p) {
  Shape s{test::polygon(p[0]), {}};
  for (size_t i = 1; i < p.size(); ++i) s.holes.push_back(test::polygon(p[i]));
  return normalize(s);
}

// Points clustered within tol: representative index per input point.
struct Clusters {
  std::vector<Vec2> centres;
  double tol;
  int find(Vec2 x) {
    for (size_t i = 0; i < centres.size(); ++i) {
      if (distance(centres[i], x) <= tol) return static_cast<int>(i);
    }
    centres.push_back(x);
    return static_cast<int>(centres.size()) - 1;
  }
  int nearest(Vec2 x) const {
    for (size_t i = 0; i < centres.size(); ++i) {
      if (distance(centres[i], x) <= tol) return static_cast<int>(i);
    }
    return -1;
  }
};

// Compares our axis with Boost's; returns "" or what differs.
std::string compareWithBoost(const IPoly& poly) {
  const Shape shape = toShape(poly);
  const double diag = shape.boundingBox().diagonal();
  const double tol = 1e-7 * diag;
  std::vector<ISeg> segs;
  for (const auto& loop : poly) {
    for (size_t i = 0; i < loop.size(); ++i) {
      const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      segs.push_back({{static_cast<long long>(a.x), static_cast<long long>(a.y)},
                      {static_cast<long long>(b.x), static_cast<long long>(b.y)}});
    }
  }
  bp::voronoi_diagram<double> vd;
  bp::construct_voronoi(segs.begin(), segs.end(), &vd);
  Clusters boost_pts{{}, tol};
  std::set<std::pair<int, int>> boost_edges;
  for (const auto& e : vd.edges()) {
    if (!e.is_finite() || !e.is_primary() || &e > e.twin()) continue;
    const Vec2 a{e.vertex0()->x(), e.vertex0()->y()}, b{e.vertex1()->x(), e.vertex1()->y()};
    if (!shape.contains(a) || !shape.contains(b) || !shape.contains(0.5 * (a + b))) continue;
    const int ia = boost_pts.find(a), ib = boost_pts.find(b);
    if (ia != ib) boost_edges.insert({std::min(ia, ib), std::max(ia, ib)});
  }

  const MedialAxis m = computeMedialAxis(shape, {.threshold_angle_deg = 180});
  std::ostringstream os;
  if (!m.error.empty()) return "engine error: " + m.error;
  for (const auto& p : checkMedialAxis(m)) os << "invariant: " << p << "\n";
  // Our MA vertices: end points of MA branches other than the initial branch points that split a
  // branch at the minimum of its radius function (interior points of a Voronoi edge, degree 2);
  // branches through those are joined.
  std::set<std::pair<int, int>> our_edges;
  std::set<int> our_pts;
  for (int b = 0; b < static_cast<int>(m.branches.size()); ++b) {
    const MaBranch& br = m.branches[b];
    auto splits = [&](int p) {
      return m.branch_points[p].kind == BranchPoint::Kind::Initial && m.branch_points[p].branches.size() == 2;
    };
    if (br.voronoi_edge || splits(br.start)) continue;
    int end = br.end, cur = b;
    while (splits(end)) {
      const auto& ip = m.branch_points[end];
      const int nb = ip.branches[0] == cur ? ip.branches[1] : ip.branches[0];
      cur = nb;
      end = m.branches[nb].start == end ? m.branches[nb].end : m.branches[nb].start;
    }
    const Vec2 pa = m.branch_points[br.start].position, pb = m.branch_points[end].position;
    const int ia = boost_pts.nearest(pa), ib = boost_pts.nearest(pb);
    if (ia < 0 || ib < 0) {
      os << "our vertex (" << (ia < 0 ? pa.x : pb.x) << ", " << (ia < 0 ? pa.y : pb.y)
         << ") is not Boost's\n";
      continue;
    }
    our_pts.insert(ia);
    our_pts.insert(ib);
    if (ia != ib) our_edges.insert({std::min(ia, ib), std::max(ia, ib)});
  }
  std::set<int> boost_used;
  for (const auto& [a, b] : boost_edges) {
    boost_used.insert(a);
    boost_used.insert(b);
  }
  for (int i : boost_used) {
    if (!our_pts.count(i)) {
      os << "Boost vertex (" << boost_pts.centres[i].x << ", " << boost_pts.centres[i].y << ") is missing\n";
    }
  }
  for (const auto& e : boost_edges) {
    if (!our_edges.count(e)) os << "Boost branch " << e.first << "-" << e.second << " is missing\n";
  }
  for (const auto& e : our_edges) {
    if (!boost_edges.count(e)) os << "our branch " << e.first << "-" << e.second << " is not Boost's\n";
  }
  return os.str();
}

std::vector<Vec2> snapped(const std::vector<Vec2>& p, double scale) {
  std::vector<Vec2> out;
  for (Vec2 v : p) {
    const Vec2 s{std::round(v.x * scale), std::round(v.y * scale)};
    if (out.empty() || s != out.back()) out.push_back(s);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

std::vector<Vec2> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

}  // namespace

TEST_CASE("mat oracle: rectangles and squares agree with Boost.Polygon") {
  for (const auto& r : {rect(0, 0, 10, 10), rect(0, 0, 20, 10), rect(-3, 5, 40, 7), rect(0, 0, 1000, 999)}) {
    INFO("rectangle " << r[2].x - r[0].x << " x " << r[2].y - r[0].y);
    CHECK(compareWithBoost({r}) == "");
  }
}

TEST_CASE("mat oracle: regular n-gons agree with Boost.Polygon") {
  for (int n : {3, 5, 6, 8, 12, 64}) {
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) p.push_back({std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)});
    INFO(n << "-gon");
    CHECK(compareWithBoost({snapped(p, 1e6)}) == "");
  }
}

// The snapped 17-gon has a cluster of nearly coincident true Voronoi vertices near its centre, about
// one unit apart at radius 1e6: the same vertex computed from two triples lands at two positions,
// each admitting a fourth element, which the tracer must recognise as one vertex.
TEST_CASE("mat oracle: the snapped regular 17-gon (near-coincident centre vertices)") {
  std::vector<Vec2> p;
  for (int i = 0; i < 17; ++i) p.push_back({std::cos(2 * kPi * i / 17), std::sin(2 * kPi * i / 17)});
  CHECK(compareWithBoost({snapped(p, 1e6)}) == "");
}

TEST_CASE("mat oracle: random convex polygons agree with Boost.Polygon") {
  const unsigned seed = 4242;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 50; ++trial) {
    // Points on a circle are in convex position.
    std::uniform_real_distribution<double> ua(0, 2 * kPi);
    std::uniform_int_distribution<int> un(3, 40);
    std::vector<double> a(un(rng));
    for (auto& x : a) x = ua(rng);
    std::sort(a.begin(), a.end());
    std::vector<Vec2> p;
    for (double t : a) p.push_back({std::cos(t), std::sin(t)});
    const auto poly = snapped(p, 1e6);
    if (poly.size() < 3) continue;
    INFO("seed " << seed << " trial " << trial);
    CHECK(compareWithBoost({poly}) == "");
  }
}

TEST_CASE("mat oracle: random star polygons (reflex vertices) agree with Boost.Polygon") {
  const unsigned seed = 99;
  std::mt19937 rng(seed);
  int valid = 0;
  for (int trial = 0; trial < 50; ++trial) {
    std::uniform_int_distribution<int> un(4, 60);
    const auto poly = snapped(test::randomStar(rng, un(rng), {0, 0}, 0.3, 1.0), 1e6);
    // Angular gaps above π make the polygon cross itself: only valid shapes go to the MAT.
    if (poly.size() < 3 || hasErrors(validate(toShape({poly})))) continue;
    ++valid;
    INFO("seed " << seed << " trial " << trial);
    CHECK(compareWithBoost({poly}) == "");
  }
  CHECK(valid > 30);
}

TEST_CASE("mat oracle: L shape, comb and square holes agree with Boost.Polygon") {
  CHECK(compareWithBoost({{{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}}) == "");
  std::vector<Vec2> comb{{0, 0}, {50, 0}, {50, 30}};
  for (int i = 4; i >= 0; --i) {
    comb.push_back({10.0 * i + 7, 30});
    comb.push_back({10.0 * i + 7, 10});
    comb.push_back({10.0 * i + 3, 10});
    comb.push_back({10.0 * i + 3, 30});
  }
  comb.push_back({0, 30});
  CHECK(compareWithBoost({comb}) == "");
  IPoly plate{rect(0, 0, 100, 100)};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) plate.push_back(rect(10 + 30 * i, 10 + 30 * j, 30 + 30 * i, 30 + 30 * j));
  }
  CHECK(compareWithBoost(plate) == "");
}

// Grids of square holes, every vertex jittered by up to 1e-7 of the diagonal: beside the walls and at
// the gaps' crossings lie nearly degenerate vertices of four or five elements, whose computed positions
// admit different elements at each. The engine traces every one, with its invariants (before the
// tracer folded two positions of one vertex into one and gave a vertex the elements found at it, 19
// of these 40 failed at every tolerance). Boost's diagram is not the oracle here: it splits such a
// vertex into vertices up to vertexSpread (4e-5 of the diagonal at these radii) apart, which the
// tracer takes as one (see mat::vertexSpread), farther apart than the comparison's 1e-7.
TEST_CASE("mat oracle: jittered grids of square holes are traced at every seed") {
  const double size = 1e9, jitter = 1e-7 * size * std::sqrt(2.0);
  int failed = 0;
  for (unsigned seed = 0; seed < 40; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    auto jittered = [&](double x, double y) {
      return Vec2{std::round(x + jitter * u(rng)), std::round(y + jitter * u(rng))};
    };
    IPoly plate{rect(0, 0, size, size)};
    const int g = 10;
    const double cell = size / g, side = cell / 2;
    for (int i = 0; i < g; ++i) {
      for (int j = 0; j < g; ++j) {
        const double x = (i + 0.25) * cell, y = (j + 0.25) * cell;
        plate.push_back(
            {jittered(x, y), jittered(x, y + side), jittered(x + side, y + side), jittered(x + side, y)});
      }
    }
    const Shape shape = toShape(plate);
    REQUIRE(!hasErrors(validate(shape)));
    const MedialAxis m = computeMedialAxis(shape, {.threshold_angle_deg = 180});
    std::string problems = m.error;
    for (const auto& p : checkMedialAxis(m)) problems += "\n" + p;
    if (!problems.empty() && ++failed <= 3) {
      INFO("seed " << seed);
      CHECK(problems == "");
    }
  }
  CHECK(failed == 0);
}

TEST_CASE("mat oracle: nearly exact grids of square holes are traced at the first tolerance") {
  // Grids of g×g square holes in the unit square, every vertex moved by up to 1e-13 or 1e-10: the
  // gaps' walls are nearly parallel, their bisectors' intersections up to 5e8 away (a parameter
  // counted from there rounded to 1e-7), and up to five elements nearly co-circular at the crossings.
  // All of these needed a second tolerance before.
  int retried = 0, cases = 0;
  for (int g : {3, 5, 6, 7}) {
    for (double eps : {1e-13, 1e-10}) {
      for (unsigned seed = 0; seed < 5; ++seed) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        auto moved = [&](double x, double y) { return Vec2{x + eps * u(rng), y + eps * u(rng)}; };
        Shape s{test::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), {}};
        const double cell = 1.0 / g, side = cell / 2;
        for (int i = 0; i < g; ++i) {
          for (int j = 0; j < g; ++j) {
            const double x = (i + 0.25) * cell, y = (j + 0.25) * cell;
            s.holes.push_back(test::polygon(
                {moved(x, y), moved(x, y + side), moved(x + side, y + side), moved(x + side, y)}));
          }
        }
        REQUIRE(!hasErrors(validate(s)));
        const MedialAxis m = computeMedialAxis(s);
        ++cases;
        INFO("g " << g << " eps " << eps << " seed " << seed);
        CHECK(m.error == "");
        CHECK(checkMedialAxis(m).empty());
        if (m.tolerance != MatParams{}.merge_tolerance * s.boundingBox().diagonal() && ++retried <= 3) {
          CHECK(m.tolerance == MatParams{}.merge_tolerance * s.boundingBox().diagonal());
        }
      }
    }
  }
  CHECK(retried == 0);
  CHECK(cases == 40);
}

TEST_CASE("mat oracle: nearly coincident vertices among hexagon holes of the 10^6 polygon plate") {
  // Seven of the benchmark's 10^6-segment plate's hexagons (on its grid of 2^30), about a vertex of
  // three elements with a fourth 1.19e-8 off its radius and a vertex of that fourth 1.04e-8 away. The
  // start took no fourth element, a branch arriving later took the other vertex for it, and the axis
  // failed at two tolerances ("branch points of elements that do not fit together").
  const double w = 1073741760;
  const IPoly plate{{{0, 0}, {w, 0}, {w, w}, {0, w}},
                    {{664994948, 886168888},
                     {665211776, 885408042},
                     {664414933, 884881388},
                     {663934944, 885490812},
                     {663919457, 886067516},
                     {664380596, 886542499}},
                    {{667630480, 885183101},
                     {667037526, 884840890},
                     {666439603, 884979660},
                     {666210170, 885835546},
                     {667069454, 886177630},
                     {667733088, 885831250}},
                    {{667145353, 887437910},
                     {666209315, 887739572},
                     {666123202, 888353372},
                     {666810445, 888895056},
                     {667260229, 889011129},
                     {667759163, 888213040}},
                    {{666272593, 890424618},
                     {666638142, 891042383},
                     {667397311, 891472570},
                     {667821686, 890775478},
                     {667588993, 890193411},
                     {667044070, 890082961}},
                    {{669448476, 885932915},
                     {670346603, 885979144},
                     {670469363, 885445342},
                     {669950477, 884815982},
                     {669244516, 884581369},
                     {668932250, 885553498}},
                    {{669122999, 887833096},
                     {669281519, 888704467},
                     {669932132, 888660113},
                     {670441742, 888316269},
                     {670494154, 887744317},
                     {669713645, 887261489}},
                    {{670234308, 891047491},
                     {670296317, 890149088},
                     {669385372, 889912376},
                     {668708482, 890311045},
                     {668844425, 890906783},
                     {669407827, 891172173}}};
  CHECK(compareWithBoost(plate) == "");
  const Shape shape = toShape(plate);
  const MedialAxis m = computeMedialAxis(shape, {.threshold_angle_deg = 180});
  CHECK(m.error == "");
  CHECK(m.tolerance == MatParams{}.merge_tolerance * shape.boundingBox().diagonal());
}

// Spiky random stars of 1,000 vertices (radii 0.3..1 of 1e6, integer coordinates): nearly flat reflex
// vertices whose two normals end at nearly coincident vertices, and near-coincident vertex clusters.
std::vector<Vec2> spikyStar(unsigned seed) {
  std::mt19937 rng(seed);
  return snapped(test::randomStar(rng, 1000, {0, 0}, 0.3, 1.0), 1e6);
}

TEST_CASE("mat oracle: 1,000-vertex random star polygons agree with Boost.Polygon") {
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto poly = spikyStar(seed);
    REQUIRE_FALSE(hasErrors(validate(toShape({poly}))));
    INFO("seed " << seed);
    CHECK(compareWithBoost({poly}) == "");
  }
}

TEST_CASE("mat oracle: the 1,000-vertex random stars of seeds 4 to 8") {
  for (unsigned seed = 4; seed <= 8; ++seed) {
    const auto poly = spikyStar(seed);
    REQUIRE_FALSE(hasErrors(validate(toShape({poly}))));
    INFO("seed " << seed);
    CHECK(compareWithBoost({poly}) == "");
  }
}

// 1,000 seeded random polygons with holes: a star-shaped outer loop (radii 0.8..1 of 1e6) and up to
// four star-shaped holes at distinct points of a 3 x 3 grid inside it (radii up to 0.15), snapped to
// integers. Stars with few vertices have long edges and wide reflex angles, many give spiky walls.
TEST_CASE("mat oracle: 1,000 random polygons with holes agree with Boost.Polygon") {
  const unsigned seed = 2026;
  std::mt19937 rng(seed);
  int compared = 0, failed = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    std::uniform_int_distribution<int> n_outer(4, 40), n_hole(3, 12), n_holes(0, 4);
    IPoly poly{snapped(test::randomStar(rng, n_outer(rng), {0, 0}, 0.8, 1.0), 1e6)};
    const std::vector<int> cells = test::distinctCells(rng, n_holes(rng));
    for (int c : cells) {
      const Vec2 centre{0.33 * (c % 3 - 1), 0.33 * (c / 3 - 1)};
      auto hole = snapped(test::randomStar(rng, n_hole(rng), centre, 0.05, 0.15), 1e6);
      std::reverse(hole.begin(), hole.end());
      poly.push_back(hole);
    }
    if (hasErrors(validate(toShape(poly)))) continue;
    ++compared;
    const std::string diff = compareWithBoost(poly);
    if (!diff.empty() && ++failed <= 5) {
      INFO("seed " << seed << " trial " << trial);
      CHECK(diff == "");
    }
  }
  CHECK(failed == 0);
  CHECK(compared > 600);
}
