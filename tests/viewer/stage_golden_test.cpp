// Pictures of the medial axis stages, rendered in process through OSMesa (no X server): goldens of the
// offsets, mat and regions stages on an L shape and on a rectangle with a hole, and assertions on
// pixels that can fail without any golden: every initial, intermediate and final branch point shows its
// layer's colour where the camera projects it, contours at two offsets are where each h puts them and
// nowhere else, the burnt band is shaded and the unburnt middle is not, hidden layers leave no pixel of
// their colour, and keys and the pointer go through the viewer's real frame code (stage keys, playback,
// next event, the MA branch under the pointer).
#include <doctest/doctest.h>

#include "golden_util.hpp"
#include "scene/mat_layers.hpp"
#include "scene/offset_layers.hpp"

using namespace matmesh;
using namespace matmesh::viewer;
using namespace matmesh::viewer::test;

namespace {

Shape lShape() { return {polygon({{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}), {}}; }

// A 12 × 8 rectangle with a 3 × 4 hole off its centre: all three kinds of branch points.
Shape frame() {
  return {polygon({{0, 0}, {12, 0}, {12, 8}, {0, 8}}), {polygon({{3, 2}, {3, 6}, {6, 6}, {6, 2}})}};
}

ShotOptions stageShot(const Shape& s, Stage stage, double h = -1.0, int width = 320, int height = 240) {
  ShotOptions o;
  o.regions = {s};
  o.width = width;
  o.height = height;
  o.panels = false;
  o.stage = stage;
  o.offset = h;
  return o;
}

std::vector<FrameInput> keyPress(int key, int times = 1) {
  std::vector<FrameInput> script;
  for (int i = 0; i < times; ++i) {
    FrameInput down;
    down.keys = {key};
    script.push_back(down);
    script.push_back({});
  }
  return script;
}

}  // namespace

TEST_CASE("golden: the offsets stage, an L shape at h = 2 and a rectangle with a hole at h = 1.2") {
  checkGolden("offsets-l", renderShot(stageShot(lShape(), Stage::Offsets, 2.0)).image);
  checkGolden("offsets-frame", renderShot(stageShot(frame(), Stage::Offsets, 1.2)).image);
}

TEST_CASE("golden: the mat stage, branches coloured by radius and branch points by kind") {
  checkGolden("mat-l", renderShot(stageShot(lShape(), Stage::Mat)).image);
  checkGolden("mat-frame", renderShot(stageShot(frame(), Stage::Mat)).image);
}

TEST_CASE("golden: the regions stage, a colour per element") {
  checkGolden("regions-l", renderShot(stageShot(lShape(), Stage::Regions)).image);
  checkGolden("regions-frame", renderShot(stageShot(frame(), Stage::Regions)).image);
}

TEST_CASE("pixels: each initial, intermediate and final branch point has its colour at its pixel") {
  const Shot shot = renderShot(stageShot(frame(), Stage::Mat, -1.0, 480, 320));
  REQUIRE(shot.domains.size() == 1);
  CHECK(shot.mat_error.empty());
  const Color colours[] = {palette::kInitial, palette::kIntermediate, palette::kFinal};
  int seen[3] = {0, 0, 0};
  for (const BranchPoint& p : shot.domains[0].axis.branch_points) {
    const int k = int(p.kind);
    if (k > 2) continue;
    INFO(kindName(p.kind) << " at (" << p.position.x << ", " << p.position.y << ")");
    CHECK(colourAt(shot, p.position, colours[k]));
    ++seen[k];
  }
  CHECK(seen[0] > 0);
  CHECK(seen[1] > 0);
  CHECK(seen[2] > 0);
}

TEST_CASE("pixels: contours at two offsets are where each h puts them, the band between is burnt") {
  const Shot near_edge = renderShot(stageShot(lShape(), Stage::Offsets, 1.0, 480, 480));
  const Shot deeper = renderShot(stageShot(lShape(), Stage::Offsets, 3.0, 480, 480));
  CHECK(near_edge.offset_h == 1.0);
  CHECK(near_edge.contours == 1);
  // The left side's offset is the line x = h.
  CHECK(colourAt(near_edge, {1.0, 15.0}, palette::kContours));
  CHECK_FALSE(colourAt(near_edge, {3.0, 15.0}, palette::kContours));
  CHECK(colourAt(deeper, {3.0, 15.0}, palette::kContours));
  CHECK_FALSE(colourAt(deeper, {1.0, 15.0}, palette::kContours));
  const Color material = over(palette::kRegionFill, palette::kBackground);
  CHECK(near(pixelAt(deeper, {1.5, 15.0}), over(palette::kBurnt, material)));
  CHECK(near(pixelAt(deeper, {5.0, 15.0}), material));
  const ImageDiff d = compareImages(near_edge.image, deeper.image);
  CHECK(d.differing > 1000);
}

TEST_CASE("pixels: hidden stage layers leave no pixel of their colour") {
  ShotOptions o = stageShot(frame(), Stage::Mat);
  CHECK(countColour(renderShot(o).image, palette::kFinal) > 20);
  o.hidden_layers = {layer::kFinalPoints};
  const Shot hidden = renderShot(o);
  CHECK(hidden.unknown_layers.empty());
  CHECK(countColour(hidden.image, palette::kFinal) == 0);
  CHECK(countColour(hidden.image, palette::kInitial) > 20);

  ShotOptions off = stageShot(lShape(), Stage::Offsets, 2.0);
  CHECK(countColour(renderShot(off).image, palette::kContours) > 100);
  off.hidden_layers = {layer::kContours};
  CHECK(countColour(renderShot(off).image, palette::kContours) == 0);
}

TEST_CASE(
    "keys: 3 shows the medial axis, Space plays the grass-fire by frames, Right goes to the next event") {
  ShotOptions o = stageShot(frame(), Stage::Shape);
  const Shot shape = renderShot(o);
  CHECK(shape.domains.empty());  // the shape stage computes no axis
  o.script = keyPress('3');
  CHECK_FALSE(renderShot(o).domains.empty());

  // Playback: h grows by speed × largest radius / 240 each frame, whatever the clock says; the same
  // script gives the same picture.
  ShotOptions play = stageShot(frame(), Stage::Offsets, 0.5);
  play.script = keyPress(' ');
  play.frames = 20;
  const Shot a = renderShot(play), b = renderShot(play);
  CHECK(a.offset_h > 0.5);
  CHECK(a.offset_h == b.offset_h);
  CHECK(compareImages(a.image, b.image).max_delta == 0);

  ShotOptions next = stageShot(frame(), Stage::Offsets, 0.5);
  next.script = keyPress(262);  // Right
  const Shot stepped = renderShot(next);
  REQUIRE_FALSE(stepped.domains.empty());
  double expected = 1e300;
  for (const OffsetStage& st : stepped.domains[0].axis.stages)
    if (st.h > 0.5) expected = std::min(expected, st.h);
  CHECK(stepped.offset_h == expected);
}

TEST_CASE("pointer: the MA branch under the pointer is hovered and highlighted") {
  ShotOptions o = stageShot(frame(), Stage::Mat, -1.0, 480, 320);
  const Shot before = renderShot(o);
  REQUIRE(before.domains.size() == 1);
  const MedialAxis& m = before.domains[0].axis;
  int b = 0;
  while (m.branches[size_t(b)].voronoi_edge) ++b;
  const Vec2 mid = m.branches[size_t(b)].pointAt(0.5);
  FrameInput pointer;
  pointer.mouse = before.camera.worldToPixel(mid);
  o.script = {pointer};
  const Shot hovered = renderShot(o);
  CHECK(hovered.hovered == PickId::branch(0, b));
  CHECK(countColour(hovered.image, palette::kHover) > countColour(before.image, palette::kHover) + 20);
}
