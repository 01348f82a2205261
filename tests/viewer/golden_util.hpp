// Helpers of the in-process picture tests (golden_test.cpp, stage_golden_test.cpp): golden images with
// the tolerance of image_compare.hpp, the options of a canvas-only shot, colours at projected points,
// pixel counts by colour, and scripted pointer and key input.
//
// Goldens live in tests/viewer/golden/; after a deliberate change regenerate them with
//   MATMESH_UPDATE_GOLDENS=1 ctest --test-dir build -R golden
// On a mismatch, NAME-expected.png, NAME-actual.png and NAME-diff.png are written to
// MATMESH_GOLDEN_OUT (the build's tests/viewer/golden-out/).
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "headless/shot.hpp"
#include "image_compare.hpp"

namespace matmesh::viewer::test {

inline const std::string kAssets = MATMESH_ASSETS;
inline const std::string kGoldenDir = MATMESH_GOLDEN_DIR;
inline const std::string kOutDir = MATMESH_GOLDEN_OUT;

inline void checkGolden(const std::string& name, const Image& actual) {
  const std::string golden = kGoldenDir + "/" + name + ".png";
  if (const char* update = std::getenv("MATMESH_UPDATE_GOLDENS"); update && std::string(update) == "1") {
    writePng(actual, golden);
    MESSAGE("updated " << golden);
    return;
  }
  std::filesystem::create_directories(kOutDir);
  if (!std::filesystem::exists(golden)) {
    writePng(actual, kOutDir + "/" + name + "-actual.png");
    FAIL_CHECK("no golden " << golden << ": MATMESH_UPDATE_GOLDENS=1 ctest -R golden makes it");
    return;
  }
  const Image expected = readPng(golden);
  const ImageDiff d = compareImages(expected, actual);
  if (!matches(d)) {
    writePng(expected, kOutDir + "/" + name + "-expected.png");
    writePng(actual, kOutDir + "/" + name + "-actual.png");
    if (d.same_size) writePng(d.diff, kOutDir + "/" + name + "-diff.png");
  }
  CHECK_MESSAGE(matches(d), name << ": " << describe(d) << " (see " << kOutDir << ")");
}

inline ShotOptions canvas(const std::string& input, int width = 320, int height = 240) {
  ShotOptions o;
  o.input = input;
  o.width = width;
  o.height = height;
  o.panels = false;
  return o;
}

inline int channel(float v) { return int(std::lround(v * 255.0f)); }

inline bool near(const std::uint8_t* p, Color c, int tol = kSmallDelta) {
  return std::abs(p[0] - channel(c.r)) <= tol && std::abs(p[1] - channel(c.g)) <= tol &&
         std::abs(p[2] - channel(c.b)) <= tol;
}

/// Whether a pixel of the 3 × 3 block around the projected point has the colour (the point is
/// continuous, the line's full-coverage core is a pixel or two wide).
inline bool colourAt(const Shot& shot, Vec2 world, Color c) {
  const Vec2 px = shot.camera.worldToPixel(world);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = int(std::floor(px.x)) + dx, y = int(std::floor(px.y)) + dy;
      if (x >= 0 && y >= 0 && x < shot.image.width && y < shot.image.height &&
          near(shot.image.pixel(x, y), c))
        return true;
    }
  return false;
}

inline const std::uint8_t* pixelAt(const Shot& shot, Vec2 world) {
  const Vec2 px = shot.camera.worldToPixel(world);
  return shot.image.pixel(int(std::floor(px.x)), int(std::floor(px.y)));
}

inline size_t countColour(const Image& img, Color c) {
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += near(img.pixel(x, y), c);
  return n;
}

/// `top` with its alpha over an opaque `bottom`, as the blend unit computes it.
inline Color over(Color top, Color bottom) {
  return {top.r * top.a + bottom.r * (1 - top.a), top.g * top.a + bottom.g * (1 - top.a),
          top.b * top.a + bottom.b * (1 - top.a), 1.0f};
}

inline FrameInput pointerAt(Vec2 px, bool left = false) {
  FrameInput in;
  in.mouse = px;
  in.buttons[0] = left;
  return in;
}

/// A key pressed for one frame and released the next (ImGui sees the press on the transition).
inline void pressKey(std::vector<FrameInput>& script, int key, bool ctrl, Vec2 mouse) {
  FrameInput down = pointerAt(mouse), up = pointerAt(mouse);
  down.keys = {key};
  down.ctrl = up.ctrl = ctrl;
  script.push_back(down);
  script.push_back(up);
}

/// A left click at px: pointer there, button down for one frame, up again.
inline void clickAt(std::vector<FrameInput>& script, Vec2 px) {
  script.push_back(pointerAt(px));
  script.push_back(pointerAt(px, true));
  script.push_back(pointerAt(px));
}

/// A closed polygon of lines through p.
inline Loop polygon(const std::vector<Vec2>& p) {
  Loop l;
  for (size_t i = 0; i < p.size(); ++i) l.elements.push_back(Line{p[i], p[(i + 1) % p.size()]});
  return l;
}

}  // namespace matmesh::viewer::test
