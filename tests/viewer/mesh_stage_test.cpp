// Pictures of the subdomains and mesh stages, rendered in process through OSMesa: goldens of both stages
// on two shipped samples (the plate and the cam), and assertions on pixels that can fail without any
// golden: inside every triangle large enough to hold a few pixels the fill is the colour of that
// triangle's quality (radius ratio, then minimum angle), a hidden layer leaves no pixel of its own, the
// subdomains before the processing rules are more than after them and the picture changes, a new size
// factor from the tuning reruns the mesh and keeps the view, and flying to the worst triangle zooms onto it.
#include <doctest/doctest.h>

#include "golden_util.hpp"
#include "headless/session.hpp"
#include "scene/mesh_layers.hpp"
#include "scene/shape_layers.hpp"
#include "scene/subdomain_layers.hpp"

using namespace matmesh;
using namespace matmesh::viewer;
using namespace matmesh::viewer::test;

namespace {

ShotOptions sampleStage(const std::string& sample, Stage stage, int width = 320, int height = 240) {
  ShotOptions o = canvas(kAssets + "/" + sample, width, height);
  o.stage = stage;
  return o;
}

// A frame after the worker is idle: the frame that takes its result and draws it.
void settle(HeadlessSession& session) {
  session.viewer().waitForPipeline();
  session.frame();
  session.frame();
}

// The incentre of a triangle and its inscribed radius.
std::pair<Vec2, double> incircle(const std::array<Vec2, 3>& t) {
  const double a = distance(t[1], t[2]), b = distance(t[2], t[0]), c = distance(t[0], t[1]);
  const double area = 0.5 * std::abs(cross(t[1] - t[0], t[2] - t[0]));
  return {(a * t[0] + b * t[1] + c * t[2]) / (a + b + c), 2.0 * area / (a + b + c)};
}

// Every triangle whose inscribed circle is at least 4 pixels across shows qualityColor of its measure at
// its incentre; returns how many were checked.
int checkTriangleColours(const HeadlessSession& session, QualityMeasure measure) {
  const Image image = session.capture();
  const ViewerState& s = session.state();
  int checked = 0;
  for (size_t d = 0; d < s.domains().size(); ++d) {
    const Mesh& m = s.domains()[d].mesh;
    for (size_t i = 0; i < m.triangles.size(); ++i) {
      const auto t = *findTriangle(s.domains(), PickId::triangle(int(d), int(i)));
      const auto [centre, r] = incircle(t);
      if (r * s.camera.scale() < 2.0) continue;
      const double u = qualityFraction(measure, qualityValue(measure, triangleQuality(t[0], t[1], t[2])));
      const Vec2 px = s.camera.worldToPixel(centre);
      INFO("triangle " << i << " of region " << d << ", quality fraction " << u);
      CHECK(near(image.pixel(int(px.x), int(px.y)), qualityColor(u)));
      ++checked;
    }
  }
  return checked;
}

}  // namespace

TEST_CASE("golden: the subdomains stage, filled by sides, ribs, projections and rule outlines") {
  checkGolden("subdomains-plate", renderShot(sampleStage("plate.json", Stage::Subdomains)).image);
  checkGolden("subdomains-cam", renderShot(sampleStage("cam.json", Stage::Subdomains)).image);
}

TEST_CASE("golden: the mesh stage, triangles filled by radius ratio under their edges") {
  checkGolden("mesh-plate", renderShot(sampleStage("plate.json", Stage::Mesh)).image);
  checkGolden("mesh-cam", renderShot(sampleStage("cam.json", Stage::Mesh)).image);
}

TEST_CASE("pixels: each triangle's fill follows its quality, radius ratio and then minimum angle") {
  ShotOptions o = sampleStage("plate.json", Stage::Mesh, 960, 640);
  o.hidden_layers = {layer::kMeshEdges, layer::kWorstTriangle};
  HeadlessSession session(o);
  settle(session);
  REQUIRE(session.state().mesh_summary.triangles > 100);
  CHECK(checkTriangleColours(session, QualityMeasure::RadiusRatio) > 100);
  const Image by_ratio = session.capture();
  session.viewer().state().quality = QualityMeasure::MinAngle;
  session.frame();
  CHECK(session.state().mesh_summary.measure == QualityMeasure::MinAngle);
  CHECK(checkTriangleColours(session, QualityMeasure::MinAngle) > 100);
  CHECK(compareImages(by_ratio, session.capture()).differing > 1000);
}

TEST_CASE("pixels: hidden mesh layers leave no pixel of their own") {
  ShotOptions o = sampleStage("plate.json", Stage::Mesh, 480, 320);
  const Shot shown = renderShot(o);
  REQUIRE_FALSE(shown.mesh_summary.worst.empty());
  CHECK(countColour(shown.image, palette::kWorstTriangle) > 50);
  o.hidden_layers = {layer::kWorstTriangle};
  const Shot hidden = renderShot(o);
  CHECK(hidden.unknown_layers.empty());
  CHECK(countColour(hidden.image, palette::kWorstTriangle) == 0);

  // Without the fill, the inside of the largest triangle shows the shape's own fill again.
  o.hidden_layers = {layer::kMeshFill, layer::kMeshEdges, layer::kWorstTriangle};
  const Shot unfilled = renderShot(o);
  const Mesh& m = unfilled.domains[0].mesh;
  size_t largest = 0;
  double largest_r = 0.0;
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    const double r = incircle(*findTriangle(unfilled.domains, PickId::triangle(0, int(i)))).second;
    if (r > largest_r) largest_r = r, largest = i;
  }
  const Vec2 centre = incircle(*findTriangle(unfilled.domains, PickId::triangle(0, int(largest)))).first;
  CHECK(near(pixelAt(unfilled, centre), over(palette::kRegionFill, palette::kBackground)));
  CHECK_FALSE(near(pixelAt(shown, centre), over(palette::kRegionFill, palette::kBackground)));
}

TEST_CASE("subdomains: before the processing rules there are more of them, and none is marked") {
  ShotOptions o = sampleStage("plate.json", Stage::Subdomains, 480, 320);
  HeadlessSession session(o);
  settle(session);
  const ViewerState& s = session.state();
  const Layer* fills = s.scene.find(layer::kSubdomains);
  REQUIRE(fills);
  const size_t after = fills->fill_rings.size();
  const size_t marked = s.scene.find(layer::kRuleMarks)->lines.size();
  CHECK(marked > 0);  // the plate's arcs are joined, its short branches merged
  const Image with_rules = session.capture();
  session.viewer().state().before_rules = true;
  session.frame();
  settle(session);
  REQUIRE(s.mat->before);
  CHECK(fills->fill_rings.size() > after);
  CHECK(fills->fill_rings.size() == s.mat->before->regions[0].decomposition.subdomains.size());
  size_t unmerged_marks = 0;
  for (const Subdomain& sd : s.mat->before->regions[0].decomposition.subdomains)
    unmerged_marks += sd.rules != 0;
  CHECK(s.scene.find(layer::kRuleMarks)->lines.size() == unmerged_marks);
  const Image before_rules = session.capture();
  CHECK(compareImages(with_rules, before_rules).differing > 500);
  // By length scale: the fill follows each subdomain's largest radius, not its sides.
  session.viewer().state().subdomain_coloring = SubdomainColoring::LengthScale;
  session.frame();
  const Image by_scale = session.capture();
  CHECK(compareImages(before_rules, by_scale).differing > 1000);
  std::filesystem::create_directories(kOutDir);
  writePng(with_rules, kOutDir + "/subdomains-after-rules.png");
  writePng(before_rules, kOutDir + "/subdomains-before-rules.png");
  writePng(by_scale, kOutDir + "/subdomains-length-scale.png");
}

TEST_CASE("tuning: a new size factor reruns the mesh only, keeps the view, and changes the picture") {
  HeadlessSession session(sampleStage("cam.json", Stage::Mesh, 480, 320));
  settle(session);
  const ViewerState& s = session.state();
  const size_t triangles = s.mesh_summary.triangles;
  const Camera camera = s.camera;
  const Image before = session.capture();
  const auto computed = s.mat->pipeline->computed_by;
  pipeline::Params p = s.params;
  p.mesh.size = 0.25;
  session.viewer().setParams(p);
  session.frame();
  settle(session);
  const auto& now = s.mat->pipeline->computed_by;
  CHECK(now[size_t(pipeline::Stage::Decompose)] == computed[size_t(pipeline::Stage::Decompose)]);  // kept
  CHECK(now[size_t(pipeline::Stage::Mesh)] == computed[size_t(pipeline::Stage::Mesh)] + 1);
  CHECK(s.mesh_summary.triangles > 2 * triangles);
  CHECK(s.camera.center() == camera.center());
  CHECK(s.camera.scale() == camera.scale());
  CHECK(compareImages(before, session.capture()).differing > 1000);
}

TEST_CASE("worst triangles: flying to the worst one centres it and zooms in") {
  HeadlessSession session(sampleStage("plate.json", Stage::Mesh, 480, 320));
  settle(session);
  const ViewerState& s = session.state();
  REQUIRE_FALSE(s.mesh_summary.worst.empty());
  const PickId worst = s.mesh_summary.worst.front().first;
  const auto t = *findTriangle(s.domains(), worst);
  const double scale = s.camera.scale();
  session.viewer().flyTo(worst);
  for (int i = 0; i < 20; ++i) session.frame();
  CHECK(s.selected == worst);
  CHECK(s.camera.scale() > 2.0 * scale);
  const Box view = s.camera.visibleWorld();
  for (Vec2 p : t) {
    CHECK(p.x > view.min.x);
    CHECK(p.x < view.max.x);
    CHECK(p.y > view.min.y);
    CHECK(p.y < view.max.y);
  }
  CHECK(countColour(session.capture(), palette::kSelection) > 20);
}

TEST_CASE("keep last good: a run that fails leaves the mesh on show and says why in the window") {
  ShotOptions o = sampleStage("plate.json", Stage::Mesh, 960, 640);
  o.panels = true;  // the banner is a panel
  HeadlessSession session(o);
  settle(session);
  const ViewerState& s = session.state();
  const size_t triangles = s.mesh_summary.triangles;
  REQUIRE(triangles > 0);
  REQUIRE(s.mat_error.empty());
  const Color banner = over(palette::kBanner, palette::kBackground);
  CHECK(countColour(session.capture(), banner) == 0);
  // A join tolerance of a fifth of the diagonal: the holes touch the outer loop, the preparation fails.
  pipeline::Params p = s.params;
  p.prepare.tolerances.gap = 0.2;
  session.viewer().setParams(p);
  session.frame();
  settle(session);
  CHECK_FALSE(s.mat_error.empty());
  CHECK(s.mat->kept);
  CHECK(s.message.level == Message::Level::Error);
  CHECK(s.message.text.find("the last good result stays") != std::string::npos);
  CHECK(s.mesh_summary.triangles == triangles);
  CHECK(s.scene.find(layer::kMeshFill)->triangles.corners.size() == triangles);  // still drawn
  const Image failed = session.capture();
  CHECK(countColour(failed, banner) > 1000);
  std::filesystem::create_directories(kOutDir);
  writePng(failed, kOutDir + "/mesh-kept-after-error.png");
}

TEST_CASE("refinement: --refine-near targets refine the mesh there and are outlined") {
  ShotOptions o = sampleStage("plate.json", Stage::Mesh, 480, 320);
  o.hidden_layers = {layer::kWorstTriangle};
  const Shot plain = renderShot(o);
  o.params.mesh.refine = {{1, -1, {}, 0.3}};  // hole 1, the circle
  const Shot refined = renderShot(o);
  CHECK(refined.mesh_summary.triangles > plain.mesh_summary.triangles + 100);
  // The outline follows the hole's boundary: in the middle of each of its arcs the outline's colour
  // shows, over the mesh or the hole.
  const MedialAxis& m = refined.domains[0].axis;
  int arcs = 0;
  for (const MatElement& e : m.elements)
    if (e.loop == 1 && e.kind == MatElement::Kind::Arc) {
      ++arcs;
      const Vec2 p = pointAt(elementGeometry(e), 0.5);
      const std::uint8_t* px = pixelAt(refined, p);
      CHECK(px[2] > px[0] + 60);  // cyan over the dark hole or the green mesh: blue well above red
      const std::uint8_t* before = pixelAt(plain, p);
      CHECK(before[2] < before[0] + 60);  // the arc's own green line without the outline
    }
  CHECK(arcs > 0);
  o.hidden_layers.push_back(layer::kRefineTargets);
  const Shot hidden = renderShot(o);
  CHECK(compareImages(refined.image, hidden.image).differing > 200);
}

TEST_CASE("cached mesh picture: a pan by whole pixels shifts it, and the shift equals a fresh drawing") {
  ShotOptions o = sampleStage("cam.json", Stage::Mesh, 480, 320);
  HeadlessSession session(o);
  settle(session);
  ViewerState& s = session.viewer().state();
  const Image before = session.capture();
  s.camera.panBy({37.0, -21.0});
  session.frame();
  const Image shifted = session.capture();
  CHECK(compareImages(before, shifted).differing > 1000);
  // A style change and back draws the picture afresh about the new centre.
  Layer* edges = s.scene.find(layer::kMeshEdges);
  REQUIRE(edges);
  const Color color = edges->style.color;
  edges->style.color = palette::kWhite;
  session.frame();
  edges->style.color = color;
  session.frame();
  const ImageDiff d = compareImages(shifted, session.capture());
  CHECK_MESSAGE(d.max_delta <= 1, describe(d));
}
