// The pipeline (pipeline.hpp): each stage's results kept per region; `rerun` recomputing from the first
// stage whose parameters changed and keeping the earlier results (seen in Result::computed_by, the run
// that computed each stage, so no test depends on timing); one Error naming the file, the stage and the
// place, with the wording `matmesh` prints; and the whole chain down to the mesh on the shipped samples.
#include <doctest/doctest.h>

#include <matmesh/pipeline.hpp>

#include <string>

#include "test_util.hpp"

using namespace matmesh;
using pipeline::Stage;

namespace {

const std::string kPlate = std::string(MATMESH_ASSETS) + "/plate.json";
const std::string kRectangle = std::string(MATMESH_ASSETS) + "/rectangle.json";

pipeline::Params until(Stage s) {
  pipeline::Params p;
  p.until = s;
  return p;
}

unsigned computedBy(const pipeline::Result& r, Stage s) { return r.computed_by[static_cast<size_t>(s)]; }

int maBranches(const MedialAxis& m) {
  int n = 0;
  for (const MaBranch& b : m.branches) n += !b.voronoi_edge;
  return n;
}

// Two squares side by side, the second with a hole outside it.
io::Drawing twoSquaresSecondBad() {
  io::Drawing d;
  d.regions.push_back({test::rectangle({0, 0}, {1, 1}), {}});
  d.regions.push_back({test::rectangle({2, 0}, {3, 1}), {test::rectangle({5, 0.2}, {5.5, 0.4})}});
  return d;
}

}  // namespace

TEST_CASE("pipeline: the plate through the medial axis keeps the region as read, approximated and its axis") {
  const pipeline::Result r = pipeline::run({kPlate}, until(Stage::Mat));
  REQUIRE(r.ok());
  CHECK(r.stages_done == 2);
  CHECK(r.has(Stage::Mat));
  CHECK_FALSE(r.has(Stage::Decompose));
  REQUIRE(r.regions.size() == 1);
  const pipeline::Region& region = r.regions[0];
  CHECK(region.input.holes.size() == 2);
  CHECK(region.shape == region.input);  // lines and arcs only: nothing to approximate
  CHECK(region.axis.error.empty());
  CHECK(checkMedialAxis(region.axis).empty());
  CHECK(region.decomposition.subdomains.empty());
  CHECK(computedBy(r, Stage::Prepare) == 1);
  CHECK(computedBy(r, Stage::Mat) == 1);
  CHECK(computedBy(r, Stage::Decompose) == 0);
  CHECK(r.seconds.mat >= 0.0);
}

TEST_CASE("pipeline: a new threshold angle recomputes the axis only; the prepared regions are kept") {
  // The 4 x 2 rectangle's right-angled corners branch at TA 170 and not at TA 80.
  const pipeline::Result first = pipeline::run({kRectangle}, until(Stage::Mat));
  REQUIRE(first.ok());
  CHECK(maBranches(first.regions[0].axis) == 5);
  pipeline::Params p = first.params;
  p.mat.threshold_angle_deg = 80;
  const pipeline::Result second = pipeline::rerun(first, p);
  REQUIRE(second.ok());
  CHECK(second.run_id == 2);
  CHECK(computedBy(second, Stage::Prepare) == 1);
  CHECK(computedBy(second, Stage::Mat) == 2);
  CHECK(second.regions[0].shape == first.regions[0].shape);
  CHECK(maBranches(second.regions[0].axis) == 1);  // only the middle branch
  CHECK(second.params.mat.threshold_angle_deg == 80);

  // The same parameters again: nothing is recomputed.
  const pipeline::Result third = pipeline::rerun(second, p);
  CHECK(third.run_id == 3);
  CHECK(computedBy(third, Stage::Prepare) == 1);
  CHECK(computedBy(third, Stage::Mat) == 2);
  CHECK(third.regions[0].axis == second.regions[0].axis);
}

TEST_CASE("pipeline: a new curve tolerance recomputes from the preparation on") {
  const pipeline::Result first = pipeline::run({kPlate}, until(Stage::Mat));
  pipeline::Params p = first.params;
  p.prepare.tolerances.curve = 1e-3;
  const pipeline::Result second = pipeline::rerun(first, p);
  REQUIRE(second.ok());
  CHECK(computedBy(second, Stage::Prepare) == 2);
  CHECK(computedBy(second, Stage::Mat) == 2);
  CHECK(second.regions[0].axis == first.regions[0].axis);  // no curves: the same axis
}

TEST_CASE("pipeline: a later `until` continues from the first stage not run; an earlier one drops the rest") {
  const pipeline::Result prepared = pipeline::run({kRectangle}, until(Stage::Prepare));
  REQUIRE(prepared.ok());
  CHECK(prepared.stages_done == 1);
  CHECK(prepared.regions[0].axis.elements.empty());
  const pipeline::Result axis = pipeline::rerun(prepared, until(Stage::Mat));
  REQUIRE(axis.ok());
  CHECK(computedBy(axis, Stage::Prepare) == 1);
  CHECK(computedBy(axis, Stage::Mat) == 2);
  CHECK_FALSE(axis.regions[0].axis.elements.empty());
  const pipeline::Result back = pipeline::rerun(axis, until(Stage::Prepare));
  CHECK(back.stages_done == 1);
  CHECK(computedBy(back, Stage::Prepare) == 1);
  CHECK(computedBy(back, Stage::Mat) == 0);
  CHECK(back.regions[0].axis.elements.empty());
}

TEST_CASE("pipeline: every parameter belongs to one stage") {
  const pipeline::Params base;
  CHECK_FALSE(pipeline::firstChangedStage(base, base).has_value());
  auto changed = [&](auto change) {
    pipeline::Params p = base;
    change(p);
    return pipeline::firstChangedStage(base, p);
  };
  CHECK(changed([](pipeline::Params& p) { p.prepare.tolerances.gap = 1e-5; }) == Stage::Prepare);
  CHECK(changed([](pipeline::Params& p) { p.prepare.tolerances.curve = 1e-3; }) == Stage::Prepare);
  CHECK(changed([](pipeline::Params& p) { p.mat.threshold_angle_deg = 120; }) == Stage::Mat);
  CHECK(changed([](pipeline::Params& p) { p.decompose.short_branch = 0.5; }) == Stage::Decompose);
  CHECK(changed([](pipeline::Params& p) { p.decompose.max_aspect = 4; }) == Stage::Decompose);
  CHECK(changed([](pipeline::Params& p) { p.mesh.size = 0.25; }) == Stage::Mesh);
  CHECK(changed([](pipeline::Params& p) { p.mesh.refine.push_back({}); }) == Stage::Mesh);
  // The coarse mesh is made from a decomposition without the processing rules.
  CHECK(changed([](pipeline::Params& p) { p.output.coarse = true; }) == Stage::Decompose);
  CHECK_FALSE(changed([](pipeline::Params& p) { p.until = Stage::Prepare; }).has_value());
}

TEST_CASE("pipeline: a file that does not read is an error of the preparation naming the file") {
  const pipeline::Result r = pipeline::run({"/nonexistent/shape.json"});
  REQUIRE(r.error);
  CHECK(r.error->stage == Stage::Prepare);
  CHECK(r.error->file == "/nonexistent/shape.json");
  CHECK(r.error->region == -1);
  CHECK(r.error->message == "/nonexistent/shape.json: cannot open the file");
  CHECK(r.error->what == "cannot open the file");
  CHECK(r.stages_done == 0);
  CHECK(r.regions.empty());
  // Rerun once the file is there: the same error (the file is still missing), computed again.
  const pipeline::Result again = pipeline::rerun(r, r.params);
  CHECK(computedBy(again, Stage::Prepare) == 2);
  CHECK(again.error == r.error);
}

TEST_CASE("pipeline: a bad file's error is the validator's finding with the file, as matmesh prints it") {
  const std::string bowtie = std::string(MATMESH_TEST_DATA) + "/bad/bowtie.json";
  const pipeline::Result r = pipeline::run({bowtie});
  REQUIRE(r.error);
  CHECK(r.error->stage == Stage::Prepare);
  CHECK(r.error->message == bowtie + ": " + r.error->what);
  CHECK(r.error->what.find("self-intersecting loop") == 0);
  CHECK(r.error->what.find("outer loop, element") != std::string::npos);
}

TEST_CASE("pipeline: an invalid second region is named by its index and in the message") {
  const pipeline::Result r = pipeline::run({"two.json", twoSquaresSecondBad()});
  REQUIRE(r.error);
  CHECK(r.error->stage == Stage::Prepare);
  CHECK(r.error->region == 1);
  CHECK(r.error->message.rfind("two.json: ", 0) == 0);
  CHECK(r.error->message.find("hole 1") != std::string::npos);
  CHECK(r.error->message.ends_with(" of region 2"));
  CHECK(r.stages_done == 0);
}

TEST_CASE(
    "pipeline: loose loops of a drawing are sorted into regions, and a crossing names its loop's origin") {
  io::Drawing d;
  d.loops = {test::rectangle({0, 0}, {4, 4}), test::rectangle({1, 1}, {2, 2})};
  const pipeline::Result r = pipeline::run({"loops.svg", d}, until(Stage::Mat));
  REQUIRE(r.ok());
  REQUIRE(r.regions.size() == 1);
  CHECK(r.regions[0].input.holes.size() == 1);
  CHECK(r.regions[0].axis.error.empty());

  io::Drawing crossing;
  crossing.loops = {test::rectangle({0, 0}, {4, 4}), test::rectangle({3, 1}, {5, 2})};
  crossing.loop_origins = {"path at line 3", "path at line 4"};
  const pipeline::Result bad = pipeline::run({"loops.svg", crossing});
  REQUIRE(bad.error);
  CHECK(bad.error->message.rfind("loops.svg: ", 0) == 0);
  CHECK(bad.error->message.find("(path at line ") != std::string::npos);
}

TEST_CASE("pipeline: a free-form curve is approximated in `shape` and kept in `input`") {
  io::Drawing d;
  Loop l{{Line{{0, 0}, {4, 0}}, Line{{4, 0}, {4, 2}}, Nurbs::bezier({{4, 2}, {3, 4}, {1, 4}, {0, 2}}),
          Line{{0, 2}, {0, 0}}}};
  d.regions.push_back({l, {}});
  const pipeline::Result r = pipeline::run({"curve.json", d}, until(Stage::Mat));
  REQUIRE(r.ok());
  const pipeline::Region& region = r.regions[0];
  CHECK(kindOf(region.input.outer.elements[2]) == ElementKind::Curve);
  for (const Element& e : region.shape.outer.elements) CHECK(kindOf(e) != ElementKind::Curve);
  CHECK(region.shape.outer.elements.size() > region.input.outer.elements.size());
  CHECK(region.axis.error.empty());
}

TEST_CASE("pipeline: the shipped samples mesh, and the mesh checks hold") {
  for (const std::string name :
       {"rectangle.json", "plate.json", "bracket.json", "cam.json", "washer-and-tab.svg"}) {
    INFO(name);
    const pipeline::Result r = pipeline::run({std::string(MATMESH_ASSETS) + "/" + name});
    REQUIRE_MESSAGE(r.ok(), r.error->message);
    CHECK(r.stages_done == pipeline::kStageCount);
    for (const pipeline::Region& region : r.regions) {
      CHECK_FALSE(region.decomposition.subdomains.empty());
      CHECK_FALSE(region.mesh.triangles.empty());
      CHECK(region.coarse.cells.empty());
      // Boundary nodes on the boundary; the area within the chord error of the arcs.
      const double diag = region.input.boundingBox().diagonal();
      CHECK(checkMesh(region.mesh, region.shape, 1e-6 * diag, 1e-2) == std::vector<std::string>{});
    }
  }
}

TEST_CASE("pipeline: the coarse mesh reruns from the decomposition, and the fine mesh comes back the same") {
  const pipeline::Result fine = pipeline::run({kRectangle});
  REQUIRE(fine.ok());
  pipeline::Params p = fine.params;
  p.output.coarse = true;
  const pipeline::Result coarse = pipeline::rerun(fine, p);
  REQUIRE_MESSAGE(coarse.ok(), coarse.error->message);
  CHECK(computedBy(coarse, Stage::Mat) == 1);
  CHECK(computedBy(coarse, Stage::Decompose) == 2);
  CHECK(computedBy(coarse, Stage::Mesh) == 2);
  const pipeline::Region& region = coarse.regions[0];
  CHECK(region.mesh.triangles.empty());
  CHECK(region.coarse.cells.size() == region.decomposition.subdomains.size());
  p.output.coarse = false;
  const pipeline::Result back = pipeline::rerun(coarse, p);
  CHECK(computedBy(back, Stage::Mesh) == 3);
  CHECK(back.regions[0].mesh == fine.regions[0].mesh);  // deterministic
  CHECK(back.regions[0].coarse.cells.empty());
}
