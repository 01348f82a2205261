// Pictures of the shape stage, rendered in process through OSMesa (no X server): golden images of the
// shipped samples, and assertions on pixels that can fail without any golden, that the boundary has
// its layer's colour where the camera projects it, that the fill covers the material and not the
// holes (the stencil even-odd rule), that a hidden layer leaves no pixel of its colour, and that
// hovering, clicking and drawing through the viewer's real frame code show what they should.
// Goldens and how to regenerate them: golden_util.hpp.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <matmesh/io.hpp>
#include <matmesh/pipeline.hpp>

#include "app/recent_files.hpp"
#include "golden_util.hpp"
#include "scene/shape_layers.hpp"

using namespace matmesh;
using namespace matmesh::viewer;
using namespace matmesh::viewer::test;

namespace fs = std::filesystem;

TEST_CASE("golden: plate, arcs and two holes (a circle and a slot)") {
  checkGolden("shape-plate", renderShot(canvas(kAssets + "/plate.json")).image);
}

TEST_CASE("golden: bracket, a concave arc and a small round hole") {
  checkGolden("shape-bracket", renderShot(canvas(kAssets + "/bracket.json")).image);
}

TEST_CASE("golden: cam, Bezier and rational curves with their biarc approximation shown") {
  ShotOptions o = canvas(kAssets + "/cam.json");
  const Shot plain = renderShot(o);
  checkGolden("shape-cam", plain.image);
  // The approximation layers are hidden by default; shown, they put their colour on the picture.
  CHECK(countColour(plain.image, palette::kApproximation) == 0);
}

TEST_CASE("pixels: boundary colours where the camera projects the boundary, fill inside, not in holes") {
  const Shot shot = renderShot(canvas(kAssets + "/plate.json", 480, 320));
  REQUIRE(shot.regions.size() == 1);
  const Shape& plate = shot.regions[0];
  // Every line's and every arc's midpoint shows its layer's colour.
  int lines = 0, arcs = 0;
  for (const Loop* loop : {&plate.outer, &plate.holes[0], &plate.holes[1]}) {
    for (const Element& e : loop->elements) {
      if (kindOf(e) == ElementKind::Line) {
        CHECK_MESSAGE(colourAt(shot, pointAt(e, 0.5), palette::kLines), "line at " << pointAt(e, 0.5).x);
        ++lines;
      } else if (kindOf(e) == ElementKind::Arc) {
        CHECK_MESSAGE(colourAt(shot, pointAt(e, 0.5), palette::kArcs), "arc at " << pointAt(e, 0.5).x);
        ++arcs;
      }
    }
  }
  CHECK(lines == 6);
  CHECK(arcs == 7);
  // Material: the fill blended over the background; inside the round hole: the background itself.
  const Vec2 material{5.0, 1.0};
  REQUIRE(plate.contains(material));
  CHECK(near(pixelAt(shot, material), over(palette::kRegionFill, palette::kBackground)));
  const Arc& hole = std::get<Arc>(plate.holes[0].elements[0]);
  CHECK(near(pixelAt(shot, hole.center), palette::kBackground));
  // Outside the plate: background.
  CHECK(near(shot.image.pixel(2, 2), palette::kBackground));
}

TEST_CASE("pixels: a hidden layer leaves no pixel of its colour") {
  ShotOptions o = canvas(kAssets + "/plate.json");
  CHECK(countColour(renderShot(o).image, palette::kArcs) > 100);
  o.hidden_layers = {layer::kArcs, layer::kFill};
  const Shot hidden = renderShot(o);
  CHECK(hidden.unknown_layers.empty());
  CHECK(countColour(hidden.image, palette::kArcs) == 0);
  CHECK(countColour(hidden.image, over(palette::kRegionFill, palette::kBackground)) == 0);
  CHECK(countColour(hidden.image, palette::kLines) > 50);
  o.hidden_layers = {"No such layer"};
  CHECK(renderShot(o).unknown_layers == std::vector<std::string>{"No such layer"});
}

TEST_CASE("pixels: the pointer over an element highlights it and a click selects it") {
  ShotOptions o = canvas(kAssets + "/plate.json", 480, 320);
  const Shot before = renderShot(o);
  const Element& bottom = before.regions[0].outer.elements[0];
  REQUIRE(kindOf(bottom) == ElementKind::Line);
  const Vec2 px = before.camera.worldToPixel(pointAt(bottom, 0.5)) + Vec2{0, 2};  // 2 px off the line
  CHECK(countColour(before.image, palette::kHover) == 0);

  o.script = {pointerAt(px)};
  const Shot hovered = renderShot(o);
  CHECK(hovered.hovered == PickId::boundaryElement(0, 0, 0));
  CHECK(colourAt(hovered, pointAt(bottom, 0.25), palette::kHover));
  CHECK_FALSE(colourAt(hovered, pointAt(hovered.regions[0].outer.elements[2], 0.5), palette::kHover));

  o.script = {pointerAt(px), pointerAt(px, true), pointerAt(px, false),
              pointerAt({5, 5})};  // click, move away
  const Shot selected = renderShot(o);
  CHECK(selected.selected == PickId::boundaryElement(0, 0, 0));
  CHECK_FALSE(selected.hovered);
  CHECK(colourAt(selected, pointAt(bottom, 0.25), palette::kSelection));
}

// A 400×400 frame of the draw mode without panels: an empty drawing fitted to 0..100.
ShotOptions drawModeShot() {
  ShotOptions o;
  o.width = 400;
  o.height = 400;
  o.panels = false;
  o.draw_mode = true;
  return o;
}

TEST_CASE("draw mode: clicks and a drag through the frame code draw a square with a bent edge") {
  ShotOptions o = drawModeShot();
  // The empty drawing fits 0..100 into the canvas; find where world points land with a first shot.
  const Camera cam = renderShot(o).camera;
  auto at = [&](double x, double y) { return cam.worldToPixel({x, y}); };
  for (Vec2 p : {at(20, 20), at(80, 20), at(80, 80), at(20, 80), at(20, 20)}) clickAt(o.script, p);
  // Drag the bottom edge's bend handle 10 units down.
  o.script.push_back(pointerAt(at(50, 20)));
  for (int i = 0; i <= 4; ++i) o.script.push_back(pointerAt(at(50, 20 - 2.5 * i), true));
  o.script.push_back(pointerAt(at(50, 10)));
  // Save as JSON (Ctrl+S) and export a PNG (P) to their default paths in the working folder.
  const fs::path saved = fs::current_path() / "drawing.json", png = fs::current_path() / "matmesh.png";
  fs::remove(saved);
  fs::remove(png);
  pressKey(o.script, 'S', true, at(50, 10));
  pressKey(o.script, 'P', false, at(50, 10));
  const Shot shot = renderShot(o);
  fs::create_directories(kOutDir);
  writePng(shot.image, kOutDir + "/draw-square.png");  // to look at
  REQUIRE(shot.draft.loops.size() == 1);
  CHECK(shot.draft.loops[0].closed);
  CHECK(shot.check.problem.empty());
  REQUIRE(shot.regions.size() == 1);
  // Snapped to the grid, the corners are exact. ImGui floors the pointer to whole pixels, so the arc
  // passes through the floored release point: its sagitta s below the 60-unit chord is about 10.
  const Vec2 px = at(50, 10);
  const double s = 20.0 - cam.pixelToWorld({std::floor(px.x), std::floor(px.y)}).y;
  CHECK(s == doctest::Approx(10).epsilon(0.05));
  const double r = (30.0 * 30.0 + s * s) / (2 * s);
  const double segment = r * r * std::acos((r - s) / r) - (r - s) * 30.0;
  CHECK(shot.regions[0].area() == doctest::Approx(3600 + segment).epsilon(1e-6));
  CHECK(colourAt(shot, {80, 35}, palette::kDraft));
  CHECK(countColour(shot.image, palette::kInvalid) == 0);
  // What was saved reads back as the same region.
  REQUIRE(fs::exists(saved));
  pipeline::Params prepare;
  prepare.until = pipeline::Stage::Prepare;
  const pipeline::Result back = pipeline::run({saved.string()}, prepare);
  REQUIRE(back.regions.size() == 1);
  CHECK(back.regions[0].input.area() == doctest::Approx(shot.regions[0].area()).epsilon(1e-12));
  REQUIRE(fs::exists(png));
  const Image exported = readPng(png.string());
  CHECK(exported.width == 400);
  CHECK(countColour(exported, palette::kDraft) > 100);
}

TEST_CASE("draw mode: a bow tie is drawn red with the validator's message") {
  ShotOptions o = drawModeShot();
  const Camera cam = renderShot(o).camera;
  for (Vec2 w : {Vec2{20, 20}, Vec2{80, 80}, Vec2{80, 20}, Vec2{20, 80}, Vec2{20, 20}}) {
    clickAt(o.script, cam.worldToPixel(w));
  }
  o.script.push_back(pointerAt({5, 5}));
  const Shot shot = renderShot(o);
  fs::create_directories(kOutDir);
  writePng(shot.image, kOutDir + "/draw-bowtie.png");
  CHECK_FALSE(shot.check.problem.empty());
  CHECK(shot.regions.empty());
  CHECK(countColour(shot.image, palette::kInvalid) > 100);
}

TEST_CASE("headless: a bad file gives the reader's error, naming the file") {
  fs::create_directories(kOutDir);
  const std::string bad = kOutDir + "/broken.json";
  std::ofstream(bad) << "{\"regions\": [ {\"outer\": [ {\"line\": [[0, 0]";
  try {
    renderShot(canvas(bad));
    FAIL("a truncated file rendered");
  } catch (const io::Error& e) {
    CHECK(std::string(e.what()).find("broken.json") != std::string::npos);
  }
}

TEST_CASE("recent files: most recent first, no duplicates, kept across restarts") {
  fs::create_directories(kOutDir);
  const std::string file = kOutDir + "/recent/recent-files.txt";
  fs::remove_all(kOutDir + "/recent");
  {
    RecentFiles recent(file);
    recent.add(kAssets + "/plate.json");
    recent.add(kAssets + "/cam.json");
    recent.add(kAssets + "/plate.json");
    REQUIRE(recent.paths().size() == 2);
    CHECK(fs::path(recent.paths()[0]).filename() == "plate.json");
  }
  RecentFiles again(file);
  REQUIRE(again.paths().size() == 2);
  CHECK(fs::path(again.paths()[1]).filename() == "cam.json");
  for (int i = 0; i < 20; ++i) again.add("file" + std::to_string(i) + ".json");
  CHECK(again.paths().size() == RecentFiles::kMax);
}
