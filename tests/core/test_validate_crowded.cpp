// Validation of crowded shapes: many long, nearly parallel, closely spaced lines, whose boxes all
// overlap (a star's rays, a leaning comb's teeth, a plate of leaning slots). Every pair within the
// touching tolerance must still be found, and only those: here all pairs of neighbours come within
// 1.5 tolerances of each other (no contact), and one pair at most closer (a touch) or across.
#include "test_util.hpp"

#include <doctest/doctest.h>
#include <matmesh/validate.hpp>

using namespace matmesh;
using namespace matmesh::test;

namespace {

constexpr int kTeeth = 300;
constexpr double kHeight = 100, kLean = 10, kWidth = 0.5;  // teeth one unit apart

// Tooth j's rising side, from its foot to its top; the lean varies a little from tooth to tooth.
Line risingSide(int j) { return {{j, 0}, {j + kLean * (1 + 0.002 * std::sin(j)), kHeight}}; }

// The top right corner of the last tooth, where the shapes' boxes end.
Vec2 topRight() { return risingSide(kTeeth - 1).b + Vec2{kWidth, 0}; }

// Where tooth j's top right corner goes: at nine tenths of the height of tooth j + 1's rising side,
// `gap` touching tolerances `eps` to its left (negative: across it).
Vec2 corner(int j, double gap, double eps) {
  const Line next = risingSide(j + 1);
  const Vec2 d = next.b - next.a;
  return next.a + 0.9 * d + gap * eps * perpLeft(d) / norm(d);
}

// The teeth of a comb, every corner 1.5 eps from the next tooth but tooth j's, at `gap` eps; each tooth
// is four points: the foot and the top of its rising side, its top right corner, its other foot.
std::vector<Vec2> teeth(int j, double gap, double eps) {
  std::vector<Vec2> p;
  for (int k = 0; k < kTeeth; ++k) {
    p.push_back(risingSide(k).a);
    p.push_back(risingSide(k).b);
    p.push_back(k + 1 < kTeeth ? corner(k, k == j ? gap : 1.5, eps) : topRight());
    p.push_back({k + kWidth, 0});
  }
  return p;
}

// One loop, the teeth on a base: elements[4j] is tooth j's rising side, 4j + 1 its top, 4j + 2 its
// falling side, 4j + 3 the gap to the next tooth.
Shape comb(int j, double gap) {
  std::vector<Vec2> p = teeth(j, gap, 1e-6 * distance({0, -1}, topRight()));
  p.push_back({kTeeth - 1 + kWidth, -1});
  p.push_back({0, -1});
  return {polygon(p), {}};
}

// The teeth as holes of a plate: tooth k is hole k + 1, its elements its foot, its falling side, its
// top and its rising side.
Shape slots(int j, double gap) {
  const Vec2 lo{-1, -1}, hi = topRight() + Vec2{2, 1};
  const std::vector<Vec2> p = teeth(j, gap, 1e-6 * distance(lo, hi));
  Shape s{rectangle(lo, hi), {}};
  for (int k = 0; k < kTeeth; ++k)
    s.holes.push_back(polygon({p[4 * k], p[4 * k + 3], p[4 * k + 2], p[4 * k + 1]}));
  return s;
}

Issue onlyError(const Shape& s) {
  const auto issues = validate(s);
  REQUIRE(issues.size() == 1);
  return issues[0];
}

}  // namespace

TEST_CASE("validate: a crowded comb passes when no two teeth touch") {
  CHECK(firstError(comb(-1, 0)) == "");
  CHECK(firstError(slots(-1, 0)) == "");
}

TEST_CASE("validate: in a crowded comb, the one tooth touching the next is found, and only that pair") {
  for (int j : {0, 137, kTeeth - 2}) {
    CAPTURE(j);
    const Issue i = onlyError(comb(j, 0.5));
    CHECK(i.what.find("touches itself at") != std::string::npos);
    CHECK(i.loop == 0);
    CHECK(i.element == 4 * j + 1);  // the top, which ends at the corner
    CHECK(i.other_loop == 0);
    CHECK(i.other_element == 4 * j + 4);
    const Issue h = onlyError(slots(j, 0.5));
    CHECK(h.what.find("loops touch at") != std::string::npos);
    CHECK(h.loop == j + 1);
    CHECK(h.element == 1);  // the falling side, which ends at the corner (before the top, which starts there)
    CHECK(h.other_loop == j + 2);
    CHECK(h.other_element == 3);
  }
}

TEST_CASE("validate: in a crowded comb, a tooth reaching across the next is a crossing") {
  // 5 tolerances across: no end point of either is within the tolerance of the other.
  const Issue i = onlyError(comb(137, -5));
  CHECK(i.what.find("crosses itself at") != std::string::npos);
  CHECK(i.element == 4 * 137 + 1);
  CHECK(i.other_element == 4 * 137 + 4);
  const Issue h = onlyError(slots(137, -5));
  CHECK(h.what.find("loops cross at") != std::string::npos);
  CHECK(h.loop == 138);
  CHECK(h.other_loop == 139);
}
