// The draw mode without a window: pointer gestures in world coordinates build loops, bend edges into
// arcs, make holes, move and delete vertices, snap, undo and redo; the draft goes through the core's
// validator exactly like a loaded file, and an invalid one is drawn red with the message's edge marked.
#include <doctest/doctest.h>

#include "scene/draft_layers.hpp"
#include "scene/draw_tool.hpp"

using namespace matmesh;
using namespace matmesh::viewer;

namespace {

constexpr double kRadius = 0.2;  // pick radius in world units

void click(DrawTool& t, Vec2 p) {
  t.press(p, kRadius);
  t.release();
}

void dragFromTo(DrawTool& t, Vec2 from, Vec2 to) {
  t.press(from, kRadius);
  for (int i = 1; i <= 4; ++i) t.drag(from + (to - from) * (i / 4.0));
  t.release();
}

// Draws the polygon and closes it on its first vertex.
void polygon(DrawTool& t, std::initializer_list<Vec2> pts) {
  for (Vec2 p : pts) click(t, p);
  click(t, *pts.begin());
}

double area(const DraftCheck& c) {
  double a = 0;
  for (const Shape& s : c.regions) a += s.area();
  return a;
}

}  // namespace

TEST_CASE("draw: clicking four corners and the first again closes a valid square") {
  DrawTool t;
  for (Vec2 p : {Vec2{0, 0}, Vec2{4, 0}, Vec2{4, 4}, Vec2{0, 4}}) click(t, p);
  CHECK(t.openLoop() == 0);
  DraftCheck open = checkDraft(t.draft());
  CHECK(open.regions.empty());
  CHECK(open.problem.empty());
  CHECK(open.note.find("open") != std::string::npos);
  click(t, {0.05, -0.05});  // within the pick radius of the first vertex
  REQUIRE(t.draft().loops.size() == 1);
  CHECK(t.draft().loops[0].closed);
  CHECK(t.draft().loops[0].points.size() == 4);
  const DraftCheck c = checkDraft(t.draft());
  CHECK(c.problem.empty());
  REQUIRE(c.regions.size() == 1);
  CHECK(area(c) == doctest::Approx(16));
}

TEST_CASE("draw: dragging an edge's middle bends it into an arc through the pointer") {
  DrawTool t;
  polygon(t, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const Vec2 middle = t.draft().loops[0].edgeMiddle(0);
  CHECK(middle == Vec2{2, 0});
  dragFromTo(t, middle, {2, -1});  // bow the bottom edge outwards by 1
  const DraftLoop& l = t.draft().loops[0];
  CHECK(l.bulges[0] == doctest::Approx(0.5));  // 2·sagitta / chord
  const Vec2 m = l.edgeMiddle(0);
  CHECK(m.x == doctest::Approx(2));
  CHECK(m.y == doctest::Approx(-1));
  const Element e = l.edge(0);
  REQUIRE(kindOf(e) == ElementKind::Arc);
  CHECK(std::get<Arc>(e).radius == doctest::Approx(2.5));  // chord 4, sagitta 1
  // The segment of a circle of radius 2.5 cut off by a chord of 4 adds to the square's 16.
  const double segment = 2.5 * 2.5 * std::acos(1.5 / 2.5) - 1.5 * 2.0;
  CHECK(area(checkDraft(t.draft())) == doctest::Approx(16 + segment));
  // Back near the chord it is straight again.
  dragFromTo(t, m, {2, -0.1});
  CHECK(t.draft().loops[0].bulges[0] == 0.0);
}

TEST_CASE("draw: a second loop inside the first is a hole") {
  DrawTool t;
  polygon(t, {{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  polygon(t, {{3, 3}, {3, 6}, {6, 6}, {6, 3}});
  const DraftCheck c = checkDraft(t.draft());
  CHECK(c.problem.empty());
  REQUIRE(c.regions.size() == 1);
  CHECK(c.regions[0].holes.size() == 1);
  CHECK(area(c) == doctest::Approx(100 - 9));
}

TEST_CASE("draw: a bow tie is invalid, drawn red, with the crossing edge marked") {
  DrawTool t;
  polygon(t, {{0, 0}, {4, 4}, {4, 0}, {0, 4}});
  const DraftCheck c = checkDraft(t.draft());
  CHECK_FALSE(c.problem.empty());
  CHECK(c.regions.empty());
  CHECK(c.loop == 0);
  CHECK(c.edge >= 0);
  Scene scene;
  buildDraftLayers(scene, t.draft(), c, {}, std::nullopt, 1e-3);
  CHECK(scene.find(layer::kDraftInvalid)->lines.size() == 4);
  CHECK(scene.find(layer::kDraftEdges)->lines.empty());
  CHECK(scene.find(layer::kDraftProblem)->lines.size() == 1);
  CHECK(scene.find(layer::kDraftProblem)->style.color == palette::kInvalid);
}

TEST_CASE("draw: moving a vertex, deleting one, and the next edge to the pointer") {
  DrawTool t;
  polygon(t, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  dragFromTo(t, {4, 4}, {6, 6});
  CHECK(t.draft().loops[0].points[2] == Vec2{6, 6});
  CHECK(t.removeAt({0.1, 4}, kRadius));
  CHECK(t.draft().loops[0].points.size() == 3);
  CHECK(area(checkDraft(t.draft())) == doctest::Approx(12));  // triangle (0,0) (4,0) (6,6)
  CHECK_FALSE(t.removeAt({2, 2}, kRadius));                   // nothing there

  click(t, {20, 20});  // starts a second, open loop
  Scene scene;
  buildDraftLayers(scene, t.draft(), checkDraft(t.draft()), {}, Vec2{25, 20}, 1e-3);
  REQUIRE(scene.find(layer::kDraftNext)->lines.size() == 1);
  CHECK(scene.find(layer::kDraftNext)->lines[0].points == std::vector<Vec2>{{20, 20}, {25, 20}});
  CHECK(t.dropOpenLoop());
  CHECK(t.draft().loops.size() == 1);
}

TEST_CASE("draw: snapping puts new and moved vertices on the grid") {
  DrawTool t;
  t.setSnap(true, 0.5);
  click(t, {0.2, 0.1});
  click(t, {1.9, 0.2});
  CHECK(t.draft().loops[0].points == std::vector<Vec2>{{0, 0}, {2, 0}});
  dragFromTo(t, {2, 0}, {2.74, 1.2});
  CHECK(t.draft().loops[0].points[1] == Vec2{2.5, 1});
}

TEST_CASE("draw: undo and redo step through snapshots of the draft") {
  DrawTool t;
  polygon(t, {{0, 0}, {4, 0}, {4, 4}});
  const Draft closed = t.draft();
  dragFromTo(t, {4, 4}, {5, 5});
  const Draft moved = t.draft();
  CHECK(t.undo());
  CHECK(t.draft() == closed);
  CHECK(t.redo());
  CHECK(t.draft() == moved);
  // Undo all the way back to nothing: 3 vertices, the close, the move.
  int steps = 0;
  while (t.undo()) ++steps;
  CHECK(steps == 5);
  CHECK(t.draft().loops.empty());
  CHECK_FALSE(t.undo());
  // A new action after undoing drops the redo history.
  click(t, {1, 1});
  CHECK_FALSE(t.canRedo());
}

TEST_CASE("draw: a pressed vertex that is not dragged does not move, and a click is no edit") {
  DrawTool t;
  polygon(t, {{0, 0}, {4, 0}, {4, 4}});
  const auto revision = t.revision();
  t.press({4.05, 0.05}, kRadius);
  t.drag({4.08, 0.02});  // inside the click threshold
  t.release();
  CHECK(t.draft().loops[0].points[1] == Vec2{4, 0});
  CHECK(t.revision() == revision);
  CHECK_FALSE(t.canRedo());
}

TEST_CASE("draw: a loaded shape with a full circle becomes an editable draft with the same area") {
  Shape s;
  s.outer = Loop{{Line{{0, 0}, {10, 0}}, Arc::fromAngles({10, 5}, 5, -kPi / 2, kPi), Line{{10, 10}, {0, 10}},
                  Line{{0, 10}, {0, 0}}}};
  s.holes.push_back(Loop{{Arc::circle({4, 5}, 2, false)}});
  const Draft d = draftFromRegions({s});
  REQUIRE(d.loops.size() == 2);
  CHECK(d.loops[1].points.size() == 2);  // the circle in two halves
  const DraftCheck c = checkDraft(d);
  CHECK(c.problem.empty());
  CHECK(area(c) == doctest::Approx(s.area()).epsilon(1e-12));
}
