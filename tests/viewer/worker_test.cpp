// The pipeline worker: what it computes (one domain per region, curves approximated, the threshold
// angle applied, the stages up to the one asked for), that a newer request supersedes an older one,
// whose result is never delivered, that a rerun recomputes only from the stage whose parameters
// changed, and that a run that fails delivers its error with the last good result.
#include <doctest/doctest.h>

#include <matmesh/approximate.hpp>

#include "app/pipeline_worker.hpp"

using namespace matmesh;
using namespace matmesh::viewer;

namespace {

Shape hexagon(Vec2 c, double radius = 1.0) {
  Loop l;
  for (int i = 0; i < 6; ++i) {
    const double a0 = kPi / 3 * i, a1 = kPi / 3 * (i + 1);
    l.elements.push_back(
        Line{c + radius * Vec2{std::cos(a0), std::sin(a0)}, c + radius * Vec2{std::cos(a1), std::sin(a1)}});
  }
  return {l, {}};
}

int maBranches(const MatDomain& d) {
  int n = 0;
  for (const MaBranch& b : d.axis.branches) n += !b.voronoi_edge;
  return n;
}

PipelineRequest axisRequest(std::uint64_t revision, std::vector<Shape> regions, double angle,
                            pipeline::Stage until = pipeline::Stage::Mat) {
  PipelineRequest r;
  r.revision = revision;
  r.name = "hexagons";
  r.regions = std::move(regions);
  r.params.mat.threshold_angle_deg = angle;
  r.params.until = until;
  return r;
}

PipelineResult submitAndTake(PipelineWorker& worker, PipelineRequest r) {
  worker.submit(std::move(r));
  worker.wait();
  std::optional<PipelineResult> result = worker.take();
  REQUIRE(result);
  return std::move(*result);
}

}  // namespace

TEST_CASE("worker: one domain per region - the threshold angle decides which corner bisectors are MA") {
  PipelineRequest r = axisRequest(7, {hexagon({0, 0}), hexagon({5, 0})}, 180.0);
  const auto all = runPipeline(r);
  REQUIRE(all->regions.size() == 2);
  CHECK(all->ok());
  CHECK(maBranches(all->regions[0]) == 6);            // the six corner bisectors meet at the centre
  CHECK_FALSE(all->has(pipeline::Stage::Decompose));  // the axis stages stop at the axis
  // The hexagon's 120° corners are above 90°: their bisectors are Voronoi edges.
  r.params.mat.threshold_angle_deg = 90.0;
  CHECK(maBranches(runPipeline(r)->regions[1]) == 0);
}

TEST_CASE("worker: a newer request supersedes an older one - results come once, never blocking") {
  bool woken = false;
  PipelineWorker worker([&] { woken = true; });
  CHECK_FALSE(worker.take());
  worker.submit(axisRequest(1, {hexagon({0, 0})}, 170.0));
  worker.submit(axisRequest(2, {hexagon({0, 0}), hexagon({3, 0})}, 170.0));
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
  PipelineWorker worker;
  const PipelineResult first = submitAndTake(worker, axisRequest(5, {hexagon({0, 0})}, 180.0));
  REQUIRE(first.error.empty());
  CHECK(first.pipeline->computed_by[size_t(pipeline::Stage::Prepare)] == 1);
  const PipelineResult second = submitAndTake(worker, axisRequest(5, {hexagon({0, 0})}, 90.0));
  CHECK(second.pipeline->computed_by[size_t(pipeline::Stage::Prepare)] == 1);  // kept
  CHECK(second.pipeline->computed_by[size_t(pipeline::Stage::Mat)] == 2);
  CHECK(maBranches(second.domains()[0]) == 0);
  // A new document revision starts afresh.
  CHECK(submitAndTake(worker, axisRequest(6, {hexagon({0, 0})}, 90.0)).pipeline->run_id == 1);
}

TEST_CASE("worker: through the mesh - a new size factor reruns the mesh only, the subdomains are kept") {
  PipelineWorker worker;
  PipelineRequest r = axisRequest(3, {hexagon({0, 0})}, 170.0, pipeline::Stage::Mesh);
  r.before_rules = true;
  const PipelineResult coarse = submitAndTake(worker, r);
  REQUIRE(coarse.error.empty());
  REQUIRE(coarse.pipeline->has(pipeline::Stage::Mesh));
  REQUIRE(coarse.before);
  CHECK_FALSE(coarse.before->params.decompose.merge_narrow);
  CHECK(coarse.before->regions[0].decomposition.subdomains.size() > 0);
  const size_t triangles = coarse.domains()[0].mesh.triangles.size();
  CHECK(triangles > 0);
  r.params.mesh.size = 0.1;
  const PipelineResult fine = submitAndTake(worker, r);
  CHECK(fine.pipeline->computed_by[size_t(pipeline::Stage::Decompose)] == 1);
  CHECK(fine.pipeline->computed_by[size_t(pipeline::Stage::Mesh)] == 2);
  CHECK(fine.domains()[0].mesh.triangles.size() > 2 * triangles);
}

TEST_CASE("worker: a run that fails keeps the last good result and says why") {
  PipelineWorker worker;
  // A hexagon with a hexagonal hole 0.37 from its sides.
  Shape washer = hexagon({0, 0});
  washer.holes.push_back(hexagon({0, 0}, 0.5).outer);
  PipelineRequest r = axisRequest(4, {washer}, 170.0, pipeline::Stage::Mesh);
  const PipelineResult good = submitAndTake(worker, r);
  REQUIRE(good.error.empty());
  CHECK_FALSE(good.kept);
  const size_t triangles = good.domains()[0].mesh.triangles.size();
  REQUIRE(triangles > 0);

  // A join tolerance of 0.3 of the diagonal (0.6): the hole touches the outer loop, the preparation fails.
  r.params.prepare.tolerances.gap = 0.3;
  const PipelineResult failed = submitAndTake(worker, r);
  REQUIRE_FALSE(failed.error.empty());
  CHECK(failed.kept);
  CHECK(failed.pipeline == good.pipeline);  // the same results, not a copy
  CHECK(failed.domains()[0].mesh.triangles.size() == triangles);

  // Back to good parameters: a new result again, from the kept stages.
  r.params.prepare.tolerances.gap = Tolerances{}.gap;
  r.params.mesh.size = 0.25;
  const PipelineResult again = submitAndTake(worker, r);
  CHECK(again.error.empty());
  CHECK_FALSE(again.kept);
  CHECK(again.pipeline->run_id == 3);  // rerun from the failed run, from its preparation on
  CHECK(again.domains()[0].mesh.triangles.size() > triangles);

  // A document whose first run fails has no good result: the failed one is on show, with its error.
  Shape bad = hexagon({0, 0});
  bad.holes.push_back(hexagon({9, 0}).outer);
  const PipelineResult first = submitAndTake(worker, axisRequest(9, {bad}, 170.0, pipeline::Stage::Mesh));
  CHECK_FALSE(first.error.empty());
  CHECK_FALSE(first.kept);
  CHECK_FALSE(first.pipeline->ok());
}
