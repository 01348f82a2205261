// What the shape stage draws: for a square plate with a round hole, which layers get which items, that
// polylines stay within the display tolerance of the elements, that picking finds the element under
// the pointer (and not in a hidden layer), and that the highlight overlays copy the picked element.
#include <doctest/doctest.h>

#include "scene/grid.hpp"
#include "scene/shape_layers.hpp"
#include "scene/tessellate.hpp"

using namespace matmesh;
using namespace matmesh::viewer;

namespace {

Loop square(double x0, double y0, double size) {
  const Vec2 a{x0, y0}, b{x0 + size, y0}, c{x0 + size, y0 + size}, d{x0, y0 + size};
  return Loop{{Line{a, b}, Line{b, c}, Line{c, d}, Line{d, a}}};
}

// A 10 × 10 plate with a round hole of radius 2 at (5, 5) and one Bezier edge along the top.
Shape plate() {
  Shape s;
  const Vec2 a{0, 0}, b{10, 0}, c{10, 10}, d{0, 10};
  s.outer.elements = {Line{a, b}, Line{b, c}, Nurbs::bezier({c, {7, 12}, {3, 8}, d}), Line{d, a}};
  s.holes.push_back(Loop{{Arc::circle({5, 5}, 2, false)}});
  return s;
}

Camera cameraFor(const Shape& s) {
  Camera c;
  c.setViewport({400, 400});
  c.fit(s.boundingBox(), {{0, 0}, {400, 400}}, 20);
  return c;
}

double maxDeviation(const Element& e, const std::vector<Vec2>& pts) {
  double worst = 0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    for (double t : {0.25, 0.5, 0.75})
      worst = std::max(worst, distanceTo(e, pts[i] + t * (pts[i + 1] - pts[i])));
  }
  return worst;
}

}  // namespace

TEST_CASE("tessellate: lines keep their two end points, arcs and curves stay within the tolerance") {
  const Element line = Line{{0, 0}, {3, 4}};
  CHECK(tessellate(line, 0.01) == std::vector<Vec2>{{0, 0}, {3, 4}});

  const Element arc = Arc::fromAngles({1, 1}, 5, 0.3, 2.0);
  for (double tol : {1e-1, 1e-3, 1e-5}) {
    const auto pts = tessellate(arc, tol);
    CHECK(pts.front() == startPoint(arc));
    CHECK(pts.back() == endPoint(arc));
    CHECK(maxDeviation(arc, pts) <= tol * 1.01);
  }
  CHECK(tessellate(arc, 1e-5).size() > tessellate(arc, 1e-3).size());

  const Element s_curve = Nurbs::bezier({{0, 0}, {1, 3}, {2, -3}, {3, 0}});
  const auto pts = tessellate(s_curve, 1e-3);
  CHECK(pts.back() == endPoint(s_curve));
  CHECK(maxDeviation(s_curve, pts) <= 1e-3 * 1.05);
}

TEST_CASE("tessellate: a full circle closes and a vanishing tolerance stays bounded") {
  const Element circle = Arc::circle({0, 0}, 1);
  const auto pts = tessellate(circle, 1e-3);
  CHECK(pts.front() == pts.back());
  CHECK(tessellate(circle, 0.0).size() <= size_t(kMaxTessellationPoints) + 1);
}

TEST_CASE("shape layers: a plate with a hole fills two rings and splits the boundary by element kind") {
  Scene scene;
  buildShapeLayers(scene, {plate()}, 1e-3, 1e-4);
  REQUIRE(scene.find(layer::kFill));
  CHECK(scene.find(layer::kFill)->fill_rings.size() == 2);
  CHECK(scene.find(layer::kLines)->lines.size() == 3);
  CHECK(scene.find(layer::kArcs)->lines.size() == 1);
  CHECK(scene.find(layer::kCurves)->lines.size() == 1);
  CHECK(scene.find(layer::kEnds)->markers.size() == 5);
  // The approximation the MAT will see: only curves, hidden until asked for, and within tolerance.
  const Layer& approx = *scene.find(layer::kApproximation);
  CHECK_FALSE(approx.style.visible);
  CHECK_FALSE(approx.lines.empty());
  const Element& curve = plate().outer.elements[2];
  for (const Polyline& pl : approx.lines)
    CHECK(maxDeviation(curve, pl.points) <= 1e-4 * plate().boundingBox().diagonal() + 1e-3);
  // Every boundary polyline names its element.
  const Polyline& hole = scene.find(layer::kArcs)->lines[0];
  CHECK(hole.pick == PickId::boundaryElement(0, 1, 0));
  CHECK(scene.find(layer::kCurves)->lines[0].pick == PickId::boundaryElement(0, 0, 2));
}

TEST_CASE("shape layers: the fill's rings follow the loops exactly where elements meet") {
  Scene scene;
  buildShapeLayers(scene, {Shape{square(0, 0, 4), {}}}, 1e-3, 1e-4);
  const auto& ring = scene.find(layer::kFill)->fill_rings[0];
  CHECK(ring.size() == 5);  // four corners and the start again
  CHECK(ring.front() == ring.back());
}

TEST_CASE("shape layers: rebuilding keeps a person's style and changes the revision") {
  Scene scene;
  buildShapeLayers(scene, {plate()}, 1e-3, 1e-4);
  Layer& arcs = *scene.find(layer::kArcs);
  arcs.style.color = Color::rgb8(1, 2, 3);
  arcs.style.visible = false;
  const auto revision = arcs.revision;
  buildShapeLayers(scene, {plate()}, 1e-4, 1e-4);
  CHECK(scene.find(layer::kArcs)->style.color == Color::rgb8(1, 2, 3));
  CHECK_FALSE(scene.find(layer::kArcs)->style.visible);
  CHECK(scene.find(layer::kArcs)->revision != revision);
}

TEST_CASE("scene: layers are kept in draw order whatever order they are made in") {
  Scene scene;
  scene.rebuild("top", "g", LayerZ::Hover, {});
  scene.rebuild("bottom", "g", LayerZ::Fill, {});
  scene.rebuild("middle", "g", LayerZ::Boundary, {});
  std::vector<std::string> names;
  for (const Layer& l : scene.layers()) names.push_back(l.name);
  CHECK(names == std::vector<std::string>{"bottom", "middle", "top"});
}

TEST_CASE("picking: the element under the pointer, none far away, none in a hidden layer") {
  const Shape s = plate();
  Scene scene;
  buildShapeLayers(scene, {s}, 1e-3, 1e-4);
  const Camera cam = cameraFor(s);
  // 2 pixels right of the bottom edge's middle.
  const auto hit = scene.pick(cam, cam.worldToPixel({5, 0}) + Vec2{0, 2}, 6);
  REQUIRE(hit);
  CHECK(hit->id == PickId::boundaryElement(0, 0, 0));
  CHECK(hit->layer == layer::kLines);
  CHECK(hit->distance_px == doctest::Approx(2).epsilon(1e-6));
  // On the hole.
  const auto on_hole = scene.pick(cam, cam.worldToPixel({7, 5}), 6);
  REQUIRE(on_hole);
  CHECK(on_hole->id == PickId::boundaryElement(0, 1, 0));
  // In the middle of the material: nothing within 6 px.
  CHECK_FALSE(scene.pick(cam, cam.worldToPixel({2, 2}), 6));
  // Hidden layers do not answer.
  scene.find(layer::kLines)->style.visible = false;
  CHECK_FALSE(scene.pick(cam, cam.worldToPixel({5, 0}), 6));
}

TEST_CASE("picking: the nearer of two elements wins") {
  Scene scene;
  buildShapeLayers(scene, {Shape{square(0, 0, 1), {}}}, 1e-3, 1e-4);
  Camera cam;
  cam.setViewport({100, 100});
  cam.fit(Box{{0, 0}, {1, 1}}, {{0, 0}, {100, 100}}, 0);  // 100 px per unit
  const auto hit =
      scene.pick(cam, cam.worldToPixel({0.97, 0.02}), 10);  // 2 px from the bottom, 3 px from the right
  REQUIRE(hit);
  CHECK(hit->id == PickId::boundaryElement(0, 0, 0));
}

TEST_CASE("highlight: hover and selection copy the picked element's polylines, empty for none") {
  Scene scene;
  buildShapeLayers(scene, {plate()}, 1e-3, 1e-4);
  const PickId hole = PickId::boundaryElement(0, 1, 0);
  buildHighlight(scene, layer::kHover, hole);
  const Layer& hover = *scene.find(layer::kHover);
  REQUIRE(hover.lines.size() == 1);
  CHECK(hover.lines[0].points == scene.find(layer::kArcs)->lines[0].points);
  CHECK(hover.markers.size() == 2);
  CHECK(hover.z > scene.find(layer::kArcs)->z);
  buildHighlight(scene, layer::kHover, {});
  CHECK(scene.find(layer::kHover)->empty());
  CHECK(findElement({plate()}, hole) != nullptr);
  CHECK(findElement({plate()}, PickId::boundaryElement(0, 2, 0)) == nullptr);
  CHECK(findElement({plate()}, PickId::boundaryElement(1, 0, 0)) == nullptr);
}

TEST_CASE("grid: spacing in 1-2-5 steps at least the asked pixels apart, snapping to its points") {
  CHECK(autoGridSpacing(100.0, 24.0) == doctest::Approx(0.5));
  CHECK(autoGridSpacing(10.0, 24.0) == doctest::Approx(5.0));
  CHECK(autoGridSpacing(1.0, 24.0) == doctest::Approx(50.0));
  CHECK(autoGridSpacing(24.0, 24.0) == doctest::Approx(1.0));
  CHECK(snapToGrid({1.26, -0.74}, 0.5) == Vec2{1.5, -0.5});
  Scene scene;
  Camera cam;
  cam.setViewport({200, 100});
  cam.fit(Box{{0, 0}, {20, 10}}, {{0, 0}, {200, 100}}, 0);
  buildGrid(scene, cam, 1.0, true);
  CHECK(scene.find(layer::kGrid)->lines.size() == 21 + 11);
  CHECK(scene.find(layer::kGridAxes)->lines.size() == 2);
  buildGrid(scene, cam, 0.1, true);  // a line every pixel: too dense to draw
  CHECK(scene.find(layer::kGrid)->empty());
}
