// What the medial axis stages draw, without GL: the offset contours at h (at distance h from the
// boundary, as many as the grass-fire has there) and the burnt region's rings, the event outline, the
// branch points by kind with one marker each, MA branches coloured per sample from the radius function,
// the maximal disc touching the boundary, the Voronoi regions (the point picked inside a region is
// nearest to that region's element), the stage names, and the merged list of events.
#include <doctest/doctest.h>

#include <matmesh/mat.hpp>

#include "scene/mat_layers.hpp"
#include "scene/offset_layers.hpp"
#include "scene/region_layers.hpp"
#include "scene/shape_layers.hpp"
#include "scene/stage.hpp"

using namespace matmesh;
using namespace matmesh::viewer;

namespace {

Loop polygon(const std::vector<Vec2>& p) {
  Loop l;
  for (size_t i = 0; i < p.size(); ++i) l.elements.push_back(Line{p[i], p[(i + 1) % p.size()]});
  return l;
}

MatDomain domain(const Shape& s) {
  MatDomain d;
  d.shape = normalize(s);
  d.axis = computeMedialAxis(d.shape);
  REQUIRE(d.axis.error == "");
  return d;
}

// A 12 × 8 rectangle with a 3 × 4 hole off its centre: initial, intermediate and final branch points.
Shape frame() {
  return {polygon({{0, 0}, {12, 0}, {12, 8}, {0, 8}}), {polygon({{3, 2}, {3, 6}, {6, 6}, {6, 2}})}};
}

// Two 10 × 10 squares joined by a 10 × 2 neck: one contour below h = 1, two above.
Shape dumbbell() {
  return {polygon({{0, 0},
                   {10, 0},
                   {10, 4},
                   {20, 4},
                   {20, 0},
                   {30, 0},
                   {30, 10},
                   {20, 10},
                   {20, 6},
                   {10, 6},
                   {10, 10},
                   {0, 10}}),
          {}};
}

double boundaryDistance(const Shape& s, Vec2 p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Element& e : s.outer.elements) d = std::min(d, distanceTo(e, p));
  for (const Loop& h : s.holes)
    for (const Element& e : h.elements) d = std::min(d, distanceTo(e, p));
  return d;
}

Camera cameraFor(const Shape& s) {
  Camera c;
  c.setViewport({600, 400});
  c.fit(s.boundingBox(), {{0, 0}, {600, 400}}, 20);
  return c;
}

}  // namespace

TEST_CASE("offset layers: the contours lie at distance h, and the grass-fire splits the dumbbell") {
  const std::vector<MatDomain> ds{domain(dumbbell())};
  Scene scene;
  CHECK(buildOffsetLayers(scene, ds, 0.5, 1e-3) == 1);
  const Layer& contours = *scene.find(layer::kContours);
  REQUIRE(contours.lines.size() == 1);
  CHECK(contours.lines[0].closed);
  for (Vec2 p : contours.lines[0].points) CHECK(boundaryDistance(ds[0].shape, p) == doctest::Approx(0.5));
  // The burnt region: the shape's loop and the contour, filled together by the even-odd rule.
  CHECK(scene.find(layer::kBurnt)->fill_rings.size() == 2);
  CHECK(buildOffsetLayers(scene, ds, 2.0, 1e-3) == 2);
  CHECK(scene.find(layer::kBurnt)->fill_rings.size() == 3);
  // Nothing burnt at 0; everything burnt, no contour, from the largest radius on.
  CHECK(buildOffsetLayers(scene, ds, 0.0, 1e-3) == 0);
  CHECK(scene.find(layer::kBurnt)->empty());
  CHECK(buildOffsetLayers(scene, ds, largestRadius(ds), 1e-3) == 0);
  CHECK(scene.find(layer::kBurnt)->fill_rings.size() == 1);
}

TEST_CASE("events: merged by h over domains - previous and next skip the event at h itself") {
  const std::vector<MatDomain> ds{domain(frame()), domain(dumbbell())};
  const auto events = offsetEvents(ds);
  REQUIRE(events.size() == ds[0].axis.stages.size() + ds[1].axis.stages.size());
  for (size_t i = 1; i < events.size(); ++i) CHECK(events[i - 1].h <= events[i].h);
  const double top = largestRadius(ds);
  CHECK(top == doctest::Approx(5));
  const double first = events.front().h;
  CHECK(adjacentEventH(events, 0.0, true, top) == first);
  CHECK(adjacentEventH(events, first, true, top) > first);
  CHECK(adjacentEventH(events, first, false, top) == first);  // nothing before the first
  CHECK(adjacentEventH(events, top, false, top) < top);

  // The event outline: its branch points, the disc of radius h at each, the elements touching them.
  Scene scene;
  const OffsetEvent& last = events.back();
  buildEventLayer(scene, ds, &last, 1e-3);
  const Layer& outline = *scene.find(layer::kEvent);
  const OffsetStage& st = ds[size_t(last.domain)].axis.stages[size_t(last.stage)];
  REQUIRE_FALSE(outline.markers.empty());
  CHECK(outline.markers[0].position ==
        ds[size_t(last.domain)].axis.branch_points[size_t(st.branch_points[0])].position);
  CHECK(outline.lines.size() >= st.branch_points.size());
  buildEventLayer(scene, ds, nullptr, 1e-3);
  CHECK(scene.find(layer::kEvent)->empty());
}

TEST_CASE("mat layers: one marker per branch point of each kind, MA branches coloured by r") {
  const std::vector<MatDomain> ds{domain(frame())};
  const MedialAxis& m = ds[0].axis;
  Scene scene;
  buildMatLayers(scene, ds, 1e-3);
  for (BranchPoint::Kind k :
       {BranchPoint::Kind::Initial, BranchPoint::Kind::Intermediate, BranchPoint::Kind::Final}) {
    size_t n = 0;
    for (const BranchPoint& p : m.branch_points) n += p.kind == k;
    INFO(kindName(k));
    CHECK(n > 0);
    CHECK(scene.find(branchPointLayer(k))->markers.size() == n);
  }
  const Layer& branches = *scene.find(layer::kMaBranches);
  const Layer& edges = *scene.find(layer::kVoronoiEdges);
  CHECK(branches.lines.size() + edges.lines.size() == m.branches.size());
  for (const Polyline& pl : branches.lines) {
    const MaBranch& b = m.branches[size_t(pl.pick.index)];
    CHECK_FALSE(b.voronoi_edge);
    REQUIRE(pl.colors.size() == pl.points.size());
    CHECK(pl.points.front() == m.branch_points[size_t(b.start)].position);
    CHECK(pl.colors.front() == radiusColor(m.branch_points[size_t(b.start)].h / largestRadius(ds)));
  }
  for (const Polyline& pl : edges.lines) CHECK(pl.colors.empty());

  // Picking a branch point at its pixel; hovering it highlights its marker.
  const Camera cam = cameraFor(ds[0].shape);
  const Marker& final_point = scene.find(layer::kFinalPoints)->markers[0];
  const auto hit = scene.pick(cam, cam.worldToPixel(final_point.position), 6);
  REQUIRE(hit);
  CHECK(hit->id == final_point.pick);
  buildHighlight(scene, layer::kHover, hit->id);
  REQUIRE(scene.find(layer::kHover)->markers.size() == 1);
  CHECK(scene.find(layer::kHover)->markers[0].position == final_point.position);
}

TEST_CASE("maximal disc: centred on the branch under the pointer, touching the boundary") {
  const std::vector<MatDomain> ds{domain(frame())};
  const MedialAxis& m = ds[0].axis;
  int tested = 0;
  for (size_t b = 0; b < m.branches.size(); ++b) {
    if (m.branches[b].voronoi_edge) continue;
    const Vec2 mid = m.branches[b].pointAt(0.5);
    const auto disc = discAt(ds, PickId::branch(0, int(b)), mid + Vec2{0.01, 0.0}, 1e-6);
    REQUIRE(disc);
    CHECK(distance(disc->center, mid) < 0.02);
    CHECK(disc->radius == doctest::Approx(boundaryDistance(ds[0].shape, disc->center)).epsilon(1e-5));
    ++tested;
  }
  CHECK(tested > 5);
  const auto at_point = discAt(ds, PickId::branchPoint(0, m.branches[0].end), {}, 1e-6);
  REQUIRE(at_point);
  CHECK(at_point->radius == m.branch_points[size_t(m.branches[0].end)].h);
  CHECK_FALSE(discAt(ds, PickId::boundaryElement(0, 0, 0), {}, 1e-6));
  Scene scene;
  buildDiscLayer(scene, at_point, 1e-3);
  CHECK(scene.find(layer::kDisc)->lines.size() == 1);
  buildDiscLayer(scene, std::nullopt, 1e-3);
  CHECK(scene.find(layer::kDisc)->empty());
}

TEST_CASE("region layers: a ring per element - the region picked at a point is its nearest element's") {
  const std::vector<MatDomain> ds{domain(frame())};
  const MedialAxis& m = ds[0].axis;
  Scene scene;
  buildRegionLayers(scene, ds, 1e-4);
  const Layer& regions = *scene.find(layer::kRegions);
  REQUIRE(regions.fill_rings.size() == m.elements.size());
  CHECK(regions.ring_colors.size() == m.elements.size());
  CHECK(scene.find(layer::kRegionEdges)->lines.size() == m.branches.size());
  scene.find(layer::kRegionEdges)->style.visible = false;  // pick the fills alone
  const Camera cam = cameraFor(ds[0].shape);
  int tested = 0;
  for (double x = 0.25; x < 12; x += 0.5) {
    for (double y = 0.25; y < 8; y += 0.5) {
      const Vec2 p{x, y};
      if (!ds[0].shape.contains(p)) continue;
      // Points within a pixel or so of a region boundary could go either way.
      std::vector<double> d;
      for (const MatElement& e : m.elements) d.push_back(distanceTo(e, p));
      std::vector<double> sorted = d;
      std::sort(sorted.begin(), sorted.end());
      if (sorted[1] - sorted[0] < 0.05) continue;
      const auto hit = scene.pick(cam, cam.worldToPixel(p), 0.5);
      REQUIRE(hit);
      REQUIRE(hit->id.kind == PickId::Kind::VoronoiRegion);
      const int nearest = int(std::min_element(d.begin(), d.end()) - d.begin());
      INFO("point (" << x << ", " << y << ")");
      CHECK(m.regions[size_t(hit->id.index)].element == nearest);
      ++tested;
    }
  }
  CHECK(tested > 100);
  buildHighlight(scene, layer::kSelection, PickId::voronoiRegion(0, 0));
  REQUIRE(scene.find(layer::kSelection)->lines.size() == 1);
  CHECK(scene.find(layer::kSelection)->lines[0].closed);
}

TEST_CASE("stages: names round-trip - every stage but the shape has layers of its own") {
  for (Stage s : kAllStages) {
    CHECK(parseStage(stageName(s)) == s);
    CHECK(stageLayers(s).empty() == (s == Stage::Shape));
    CHECK(needsMedialAxis(s) == (s != Stage::Shape));
  }
  CHECK_FALSE(parseStage("strips"));
}
