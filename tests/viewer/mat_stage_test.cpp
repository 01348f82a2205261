// The medial axis stages of a running viewer, frame by frame off-screen (no X server): a new threshold
// angle through the function the Stage panel's slider calls re-runs the axis on the worker and the new
// axis replaces the old on the canvas (a 16-gon's corners are MA branches at TA 180 and not at TA 150),
// and an error of the pipeline (a hole outside its outer loop, which its preparation refuses) shows the
// error banner over the canvas, names the place in the state and the status line, and draws no axis.
#include <doctest/doctest.h>

#include <filesystem>
#include <matmesh/validate.hpp>

#include "golden_util.hpp"
#include "headless/session.hpp"
#include "scene/mat_layers.hpp"

using namespace matmesh;
using namespace matmesh::viewer;
using namespace matmesh::viewer::test;

namespace {

// A circle drawn as a regular 16-gon: every corner has a material angle of 157.5°.
Shape polygonCircle() {
  std::vector<Vec2> p;
  for (int i = 0; i < 16; ++i) p.push_back(10.0 * Vec2{std::cos(kPi / 8 * i), std::sin(kPi / 8 * i)});
  return {polygon(p), {}};
}

ShotOptions stageSession(const Shape& s, Stage stage) {
  ShotOptions o;
  o.regions = {s};
  o.width = 480;
  o.height = 320;
  o.stage = stage;
  return o;
}

// A frame after the worker is idle: the frame that takes its result and draws it.
void settle(HeadlessSession& session) {
  session.viewer().waitForPipeline();
  session.frame();
}

int maBranches(const ViewerState& s) {
  int n = 0;
  for (const MatDomain& d : s.domains())
    for (const MaBranch& b : d.axis.branches) n += !b.voronoi_edge;
  return n;
}

size_t drawnMaBranches(const ViewerState& s) {
  const Layer* l = s.scene.find(layer::kMaBranches);
  return l ? l->lines.size() : 0;
}

}  // namespace

TEST_CASE("threshold angle: a new TA re-runs the axis of a 16-gon and the new one replaces the old") {
  HeadlessSession session(stageSession(polygonCircle(), Stage::Mat));
  session.frame();
  settle(session);
  const ViewerState& s = session.state();
  session.viewer().setThresholdAngle(180.0);
  session.frame();  // asks the worker
  settle(session);
  REQUIRE(s.mat);
  CHECK(s.mat->params().mat.threshold_angle_deg == 180.0);
  CHECK(maBranches(s) == 16);  // every corner bisector, meeting at the centre
  CHECK(drawnMaBranches(s) == 16);
  const std::uint64_t serial = s.mat_serial;
  const Image branched = session.capture();

  session.viewer().setThresholdAngle(150.0);
  session.frame();
  settle(session);
  CHECK(s.mat->params().mat.threshold_angle_deg == 150.0);
  CHECK(s.mat_serial != serial);
  CHECK(maBranches(s) == 0);  // 157.5° corners above TA: their bisectors are Voronoi edges only
  CHECK(drawnMaBranches(s) == 0);
  CHECK(compareImages(branched, session.capture()).differing > 100);

  // Two changes in a row before the worker is done: the picture ends on the newest.
  session.viewer().setThresholdAngle(120.0);
  session.frame();
  session.viewer().setThresholdAngle(180.0);
  session.frame();
  settle(session);
  CHECK(s.mat->params().mat.threshold_angle_deg == 180.0);
  CHECK(drawnMaBranches(s) == 16);
}

TEST_CASE("pipeline error: a hole outside its outer loop shows the banner and names the place") {
  const Shape bad{polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}}),
                  {polygon({{20, 5}, {21, 5}, {21, 6}, {20, 6}})}};
  REQUIRE_MESSAGE(hasErrors(validate(bad)), "the test needs a shape the pipeline refuses");
  const Color banner = over(palette::kBanner, palette::kBackground);

  {
    HeadlessSession session(stageSession(bad, Stage::Mat));
    session.frame();
    settle(session);
    session.frame();  // the banner window sizes itself in its first frame
    const ViewerState& s = session.state();
    // As `matmesh` would say it of a file: the document's name, what and where.
    CHECK(s.mat_error == "shape: hole lies outside the outer loop, hole 1");
    CHECK(s.message.level == Message::Level::Error);
    CHECK(s.message.text == "medial axis: " + s.mat_error);
    CHECK(drawnMaBranches(s) == 0);
    const Image shown = session.capture();
    std::filesystem::create_directories(kOutDir);
    writePng(shown, kOutDir + "/engine-error.png");
    CHECK(countColour(shown, banner) > 2000);
    // The shape stage shows no axis and so no engine error.
    session.viewer().setStage(Stage::Shape);
    session.frame();
    CHECK(countColour(session.capture(), banner) == 0);
  }
  // One session at a time: each owns the current GL and ImGui contexts.
  HeadlessSession good(stageSession(polygonCircle(), Stage::Mat));
  good.frame();
  settle(good);
  CHECK(good.state().mat_error.empty());
  CHECK(countColour(good.capture(), banner) == 0);
}
