// The medial axis worker: what it computes (one domain per region, curves approximated, the threshold
// angle applied), and that a newer request supersedes an older one, whose result is never delivered.
#include <doctest/doctest.h>

#include <matmesh/approximate.hpp>

#include "app/mat_worker.hpp"

using namespace matmesh;
using namespace matmesh::viewer;

namespace {

Shape hexagon(Vec2 c) {
  Loop l;
  for (int i = 0; i < 6; ++i) {
    const double a0 = kPi / 3 * i, a1 = kPi / 3 * (i + 1);
    l.elements.push_back(Line{c + Vec2{std::cos(a0), std::sin(a0)}, c + Vec2{std::cos(a1), std::sin(a1)}});
  }
  return {l, {}};
}

int maBranches(const MatDomain& d) {
  int n = 0;
  for (const MaBranch& b : d.axis.branches) n += !b.voronoi_edge;
  return n;
}

}  // namespace

TEST_CASE("worker: one domain per region - the threshold angle decides which corner bisectors are MA") {
  MatRequest r{7, "hexagons", {hexagon({0, 0}), hexagon({5, 0})}, kDefaultCurveTolerance, 180.0};
  const MatResult all = computeDomains(r);
  CHECK(all.revision == 7);
  REQUIRE(all.domains().size() == 2);
  CHECK(all.error.empty());
  CHECK(maBranches(all.domains()[0]) == 6);  // the six corner bisectors meet at the centre
  // The hexagon's 120° corners are above 90°: their bisectors are Voronoi edges.
  r.threshold_angle_deg = 90.0;
  CHECK(maBranches(computeDomains(r).domains()[1]) == 0);
}

TEST_CASE("worker: a newer request supersedes an older one - results come once, never blocking") {
  bool woken = false;
  MatWorker worker([&] { woken = true; });
  CHECK_FALSE(worker.take());
  worker.submit({1, "one", {hexagon({0, 0})}, kDefaultCurveTolerance, 170.0});
  worker.submit({2, "two", {hexagon({0, 0}), hexagon({3, 0})}, kDefaultCurveTolerance, 170.0});
  worker.wait();
  CHECK_FALSE(worker.busy());
  CHECK(woken);
  const auto r = worker.take();
  REQUIRE(r);
  CHECK(r->revision == 2);
  CHECK(r->domains().size() == 2);
  CHECK(r->ms >= 0.0);
  CHECK_FALSE(worker.take());
}

TEST_CASE("worker: a new threshold angle for the same document reruns the axis from the prepared regions") {
  MatWorker worker;
  worker.submit({5, "hexagon", {hexagon({0, 0})}, kDefaultCurveTolerance, 180.0});
  worker.wait();
  const auto first = worker.take();
  REQUIRE(first);
  REQUIRE(first->error.empty());
  CHECK(first->pipeline->computed_by[size_t(pipeline::Stage::Prepare)] == 1);
  worker.submit({5, "hexagon", {hexagon({0, 0})}, kDefaultCurveTolerance, 90.0});
  worker.wait();
  const auto second = worker.take();
  REQUIRE(second);
  CHECK(second->pipeline->computed_by[size_t(pipeline::Stage::Prepare)] == 1);  // kept
  CHECK(second->pipeline->computed_by[size_t(pipeline::Stage::Mat)] == 2);
  CHECK(maBranches(second->domains()[0]) == 0);
  // A new document revision starts afresh.
  worker.submit({6, "hexagon", {hexagon({0, 0})}, kDefaultCurveTolerance, 90.0});
  worker.wait();
  const auto third = worker.take();
  REQUIRE(third);
  CHECK(third->pipeline->run_id == 1);
}
