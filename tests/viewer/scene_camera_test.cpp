// The camera: world ↔ pixel maps are inverses, zoom keeps the point under the cursor, fit shows the
// whole box inside the canvas with its margin and centres it there.
#include <doctest/doctest.h>

#include "scene/camera.hpp"

using namespace matmesh;
using namespace matmesh::viewer;

namespace {

Box box(Vec2 a, Vec2 b) {
  Box r;
  r.add(a);
  r.add(b);
  return r;
}

}  // namespace

TEST_CASE("camera: pixel and world maps are inverses, y points down on screen") {
  Camera c;
  c.setViewport({800, 600});
  c.fit(box({-3, 2}, {7, 9}), {{0, 0}, {800, 600}});
  for (Vec2 w : {Vec2{0, 0}, Vec2{-3, 9}, Vec2{1e3, -5e2}}) {
    const Vec2 back = c.pixelToWorld(c.worldToPixel(w));
    CHECK(back.x == doctest::Approx(w.x).epsilon(1e-12));
    CHECK(back.y == doctest::Approx(w.y).epsilon(1e-12));
  }
  CHECK(c.worldToPixel({0, 1}).y < c.worldToPixel({0, 0}).y);
}

TEST_CASE("camera: zooming about a pixel keeps the world point under it") {
  Camera c;
  c.setViewport({1280, 800});
  c.fit(box({0, 0}, {10, 5}), {{0, 0}, {1280, 800}});
  const Vec2 cursor{1000, 123};
  const Vec2 before = c.pixelToWorld(cursor);
  const double scale = c.scale();
  c.zoomAbout(cursor, 3.0);
  CHECK(c.scale() == doctest::Approx(3.0 * scale));
  const Vec2 after = c.pixelToWorld(cursor);
  CHECK(after.x == doctest::Approx(before.x).epsilon(1e-12));
  CHECK(after.y == doctest::Approx(before.y).epsilon(1e-12));
  c.zoomAbout(cursor, 1e30);  // clamped, not infinite
  CHECK(c.scale() == doctest::Approx(scale * Camera::kZoomRange));
}

TEST_CASE("camera: pan moves the picture with the drag") {
  Camera c;
  c.setViewport({400, 400});
  c.fit(box({0, 0}, {1, 1}), {{0, 0}, {400, 400}});
  const Vec2 p = c.worldToPixel({0.25, 0.75});
  c.panBy({30, -20});
  const Vec2 q = c.worldToPixel({0.25, 0.75});
  CHECK(q.x == doctest::Approx(p.x + 30));
  CHECK(q.y == doctest::Approx(p.y - 20));
}

TEST_CASE("camera: fit shows the box inside the canvas rect, centred, with the margin") {
  Camera c;
  c.setViewport({1280, 800});
  const PixelRect canvas{{330, 20}, {1280, 775}};  // what the side panel and bars leave
  const Box b = box({-2, -1}, {8, 3});
  c.fit(b, canvas, 24);
  const Vec2 lo = c.worldToPixel(b.min), hi = c.worldToPixel(b.max);
  // Wider than tall: the width is the binding side.
  CHECK(hi.x - lo.x == doctest::Approx(canvas.size().x - 48));
  CHECK(lo.x == doctest::Approx(canvas.min.x + 24));
  CHECK((lo.y + hi.y) / 2 == doctest::Approx(canvas.center().y));
  CHECK(lo.y <= canvas.max.y - 24);
  CHECK(hi.y >= canvas.min.y + 24);
}

TEST_CASE("camera: a degenerate box (a point, a vertical segment) fits without dividing by zero") {
  Camera c;
  c.setViewport({100, 100});
  c.fit(box({5, 5}, {5, 5}), {{0, 0}, {100, 100}});
  CHECK(std::isfinite(c.scale()));
  CHECK(c.worldToPixel({5, 5}).x == doctest::Approx(50));
  c.fit(box({0, 0}, {0, 10}), {{0, 0}, {100, 100}}, 10);
  CHECK(c.scale() == doctest::Approx(8.0));
}
