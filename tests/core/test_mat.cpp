// The medial axis transform (mat.hpp) on shapes whose axis is known in closed form.
#include <matmesh/mat.hpp>

#include "test_util.hpp"

#include <doctest/doctest.h>

#include <sstream>

using namespace matmesh;

namespace {

std::string problems(const MedialAxis& m) {
  std::ostringstream os;
  os << m.error;
  for (const auto& p : checkMedialAxis(m)) os << "\n" << p;
  return os.str();
}

int count(const MedialAxis& m, BranchPoint::Kind k) {
  int n = 0;
  for (const auto& p : m.branch_points) n += p.kind == k;
  return n;
}

int medialBranches(const MedialAxis& m) {
  int n = 0;
  for (const auto& b : m.branches) n += !b.voronoi_edge;
  return n;
}

}  // namespace

TEST_CASE("mat: a square has four corner branches meeting in one final point at its centre") {
  Shape s{test::rectangle({0, 0}, {2, 2}), {}};
  const MedialAxis m = computeMedialAxis(s, {.threshold_angle_deg = 180});
  INFO(m);
  REQUIRE(problems(m) == "");
  CHECK(count(m, BranchPoint::Kind::Final) == 1);
  CHECK(count(m, BranchPoint::Kind::ConvexVertex) == 4);
  CHECK(medialBranches(m) == 4);
  REQUIRE(m.stages.size() == 1);
  CHECK(m.stages[0].h == doctest::Approx(1.0));
}
