// The medial axis as JSON and SVG (mat_io.hpp): the document against the MedialAxis it came from and
// against closed-form geometry, the samples against brute-force distances to the shape's boundary, the
// region polygons against the shape's area, and the picture against an XML parser.
#include <matmesh/mat.hpp>
#include <matmesh/mat_io.hpp>

#include "test_util.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

using namespace matmesh;
using nlohmann::json;

namespace {

const char* jsonKind(BranchPoint::Kind k) {
  static const char* names[] = {"initial", "intermediate", "final", "convex_vertex", "boundary_vertex"};
  return names[static_cast<int>(k)];
}

MedialAxis axisOf(const Shape& s) {
  MedialAxis m = computeMedialAxis(s);
  INFO(m);
  REQUIRE(m.error == "");
  REQUIRE(checkMedialAxis(m).empty());
  return m;
}

double distanceToPolyline(Vec2 p, const json& samples) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < samples.size(); ++i) {
    const Vec2 a{samples[i][0].get<double>(), samples[i][1].get<double>()};
    const Vec2 b{samples[i + 1][0].get<double>(), samples[i + 1][1].get<double>()};
    d = std::min(d, distanceToSegment(p, a, b));
  }
  return d;
}

double signedArea(const json& polygon) {
  double a = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % polygon.size()];
    a += p[0].get<double>() * q[1].get<double>() - q[0].get<double>() * p[1].get<double>();
  }
  return a / 2;
}

struct Case {
  const char* name;
  Shape shape;
};

std::vector<Case> polygonShapes() {
  std::mt19937 rng(7);
  return {
      {"regular hexagon", {test::regularPolygon({0, 0}, 1, 6), {}}},
      {"L shape", {test::polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}), {}}},
      {"square with a square hole",
       {test::rectangle({0, 0}, {3, 3}), {test::rectangle({1, 1.2}, {1.8, 2}).reversed()}}},
      {"random star of seed 7", {test::polygon(test::randomStar(rng, 12, {0, 0}, 0.6, 1.0)), {}}},
  };
}

}  // namespace

TEST_CASE("mat io: the 2 x 1 rectangle's document matches its medial axis and the closed form") {
  const Shape s{test::rectangle({0, 0}, {2, 1}), {}};
  const MedialAxis m = axisOf(s);
  const json j = io::matToJson({m}, "rectangle", 170);
  CHECK(j["file"] == "rectangle");
  CHECK(j["threshold_angle"] == 170.0);
  REQUIRE(j["elements"].size() == 4);
  REQUIRE(j["branch_points"].size() == m.branch_points.size());
  REQUIRE(j["branches"].size() == m.branches.size());
  REQUIRE(j["regions"].size() == 4);
  for (const auto& e : j["elements"]) CHECK(e["kind"] == "line");

  std::vector<json> corners, inner;
  for (size_t i = 0; i < m.branch_points.size(); ++i) {
    const json& p = j["branch_points"][i];
    const BranchPoint& q = m.branch_points[i];
    CHECK(p["kind"] == jsonKind(q.kind));
    CHECK(p["x"].get<double>() == q.position.x);
    CHECK(p["y"].get<double>() == q.position.y);
    CHECK(p["h"].get<double>() == q.h);
    CHECK(p["elements"].get<std::vector<int>>() == std::vector<int>(q.elements.begin(), q.elements.end()));
    CHECK(p["branches"].get<std::vector<int>>() == std::vector<int>(q.branches.begin(), q.branches.end()));
    (p["kind"] == "convex_vertex" ? corners : inner).push_back(p);
  }
  REQUIRE(corners.size() == 4);
  for (const auto& c : corners) {
    CHECK(c["h"].get<double>() == 0.0);
    CHECK((c["x"] == 0.0 || c["x"] == 2.0));
    CHECK((c["y"] == 0.0 || c["y"] == 1.0));
  }
  // The two points where the corner bisectors meet, at distance 0.5 from three sides each.
  REQUIRE(inner.size() == 2);
  std::sort(inner.begin(), inner.end(), [](const json& a, const json& b) { return a["x"] < b["x"]; });
  for (int k = 0; k < 2; ++k) {
    CHECK(inner[k]["x"].get<double>() == doctest::Approx(0.5 + k));
    CHECK(inner[k]["y"].get<double>() == doctest::Approx(0.5));
    CHECK(inner[k]["h"].get<double>() == doctest::Approx(0.5));
    CHECK(inner[k]["elements"].size() == 3);
  }
  // Every branch is a line: its two samples are its end points, with r 0 at a corner and 0.5 inside.
  for (const auto& b : j["branches"]) {
    CHECK(b["curve"] == "line");
    CHECK(b["voronoi_edge"] == false);
    REQUIRE(b["samples"].size() == 2);
    for (const auto& smp : b["samples"]) {
      const Vec2 p{smp[0].get<double>(), smp[1].get<double>()};
      CHECK(smp[2].get<double>() == doctest::Approx(std::min({p.x, 2 - p.x, p.y, 1 - p.y})));
    }
  }
  // One offset stage: the contour collapses onto the middle branch at h = 0.5.
  REQUIRE(j["stages"].size() == 1);
  CHECK(j["stages"][0]["h"].get<double>() == doctest::Approx(0.5));
  CHECK(j["stages"][0]["branch_points"].size() == 2);
  // The regions of the long sides are trapezoids of area 0.75, those of the short sides triangles of 0.25.
  double total = 0;
  for (const auto& r : j["regions"]) {
    const double a = signedArea(r["boundary"]);
    CHECK(a == doctest::Approx(r["boundary"].size() == 4 ? 0.75 : 0.25));
    total += a;
  }
  CHECK(total == doctest::Approx(2.0));
}

TEST_CASE("mat io: the first and last samples of every branch are its end branch points") {
  for (const auto& c : polygonShapes()) {
    CAPTURE(c.name);
    const MedialAxis m = axisOf(c.shape);
    const json j = io::matToJson({m}, c.name, 170);
    for (const auto& b : j["branches"]) {
      const auto& ps = j["branch_points"][b["start"].get<int>()];
      const auto& pe = j["branch_points"][b["end"].get<int>()];
      const auto& s = b["samples"];
      REQUIRE(s.size() >= 2);
      CHECK(s.front() == json::array({ps["x"], ps["y"], ps["h"]}));
      CHECK(s.back() == json::array({pe["x"], pe["y"], pe["h"]}));
      if (b["curve"] == "line") CHECK(s.size() == 2);
    }
  }
}

TEST_CASE("mat io: every sample's r is its distance to the boundary, found by brute force") {
  for (const auto& c : polygonShapes()) {
    CAPTURE(c.name);
    const MedialAxis m = axisOf(c.shape);
    const double diag = c.shape.boundingBox().diagonal();
    const json j = io::matToJson({m}, c.name, 170);
    int samples = 0;
    for (size_t b = 0; b < j["branches"].size(); ++b) {
      for (const auto& s : j["branches"][b]["samples"]) {
        const Vec2 p{s[0].get<double>(), s[1].get<double>()};
        CAPTURE(b);
        CAPTURE(p);
        CHECK(c.shape.contains(p));
        CHECK(std::abs(test::boundaryDistance(c.shape, p) - s[2].get<double>()) <= 1e-9 * diag);
        ++samples;
      }
    }
    CHECK(samples >= 2 * static_cast<int>(m.branches.size()));
  }
}

TEST_CASE("mat io: the polylines of conic branches stay within 1e-4 of the diagonal of the exact curves") {
  int conics = 0;
  for (const auto& c : polygonShapes()) {
    CAPTURE(c.name);
    const MedialAxis m = axisOf(c.shape);
    const double diag = c.shape.boundingBox().diagonal();
    const json j = io::matToJson({m}, c.name, 170);
    for (size_t b = 0; b < m.branches.size(); ++b) {
      const json& samples = j["branches"][b]["samples"];
      if (m.branches[b].curve.kind == MaCurve::Kind::Line) continue;
      ++conics;
      CAPTURE(b);
      CHECK(samples.size() < 200);  // adaptive, not dense
      double worst = 0;
      for (int k = 0; k <= 1000; ++k)
        worst = std::max(worst, distanceToPolyline(m.branches[b].pointAt(k / 1000.0), samples));
      CHECK(worst <= 1e-4 * diag);
    }
  }
  CHECK(conics >= 4);  // the parabolas about the reflex vertices
}

TEST_CASE("mat io: the Voronoi region polygons are counter-clockwise and tile the shape") {
  for (const auto& c : polygonShapes()) {
    CAPTURE(c.name);
    const MedialAxis m = axisOf(c.shape);
    const json j = io::matToJson({m}, c.name, 170);
    REQUIRE(j["regions"].size() == m.elements.size());
    double total = 0;
    for (size_t r = 0; r < m.regions.size(); ++r) {
      const json& poly = j["regions"][r]["boundary"];
      CAPTURE(r);
      CHECK(j["regions"][r]["element"] == r);
      REQUIRE(poly.size() >= 3);
      const double a = signedArea(poly);
      CHECK(a > 0);
      total += a;
    }
    // Chords of conics cut off at most tolerance times length.
    CHECK(total == doctest::Approx(c.shape.area()).epsilon(1e-4));
  }
}

TEST_CASE("mat io: two domains are numbered globally and every entry names its domain") {
  const Shape a{test::rectangle({0, 0}, {2, 1}), {}};
  const Shape b{test::polygon({{3, 0}, {5, 0}, {5, 1}, {4, 1}, {4, 2}, {3, 2}}), {}};
  const MedialAxis ma = axisOf(a), mb = axisOf(b);
  const json j = io::matToJson({ma, mb}, "two", 170);
  REQUIRE(j["elements"].size() == ma.elements.size() + mb.elements.size());
  REQUIRE(j["branch_points"].size() == ma.branch_points.size() + mb.branch_points.size());
  REQUIRE(j["branches"].size() == ma.branches.size() + mb.branches.size());
  REQUIRE(j["regions"].size() == ma.regions.size() + mb.regions.size());
  CHECK(j["stages"].size() == ma.stages.size() + mb.stages.size());
  for (size_t i = 0; i < j["elements"].size(); ++i)
    CHECK(j["elements"][i]["domain"] == (i < ma.elements.size() ? 0 : 1));
  for (size_t i = 0; i < j["branches"].size(); ++i) {
    const json& br = j["branches"][i];
    const int d = br["domain"];
    CHECK(d == (i < ma.branches.size() ? 0 : 1));
    for (const char* end : {"start", "end"}) {
      const json& p = j["branch_points"][br[end].get<int>()];
      CHECK(p["domain"] == d);
      const auto incident = p["branches"].get<std::vector<int>>();
      CHECK(std::find(incident.begin(), incident.end(), static_cast<int>(i)) != incident.end());
    }
    for (const auto& e : br["elements"]) CHECK(j["elements"][e.get<int>()]["domain"] == d);
  }
  for (size_t r = 0; r < j["regions"].size(); ++r) CHECK(j["regions"][r]["element"] == r);
  for (size_t k = 1; k < j["stages"].size(); ++k) CHECK(j["stages"][k - 1]["h"] <= j["stages"][k]["h"]);
  // The document reads back to the same numbers: full double precision.
  CHECK(json::parse(j.dump()) == j);
}

TEST_CASE(
    "mat io: the SVG is XML with one polyline per branch, one polygon per region, one marker per point") {
  for (const auto& c : polygonShapes()) {
    CAPTURE(c.name);
    const MedialAxis m = axisOf(c.shape);
    const std::string svg = io::matToSvg({m}, std::string(c.name) + " <&>");
    pugi::xml_document doc;
    const pugi::xml_parse_result ok = doc.load_string(svg.c_str());
    INFO(ok.description());
    REQUIRE(ok);
    const pugi::xml_node root = doc.child("svg");
    REQUIRE(root);
    CHECK(std::string(root.child_value("title")) == std::string(c.name) + " <&>");
    std::istringstream view(root.attribute("viewBox").value());
    double x, y, w, h;
    view >> x >> y >> w >> h;
    REQUIRE(!view.fail());
    CHECK((w > 0 && h > 0));
    std::map<int, int> branches;
    int ma = 0, regions = 0, points = 0;
    for (const auto& n : doc.select_nodes("//polyline[@data-branch]")) {
      ++branches[n.node().attribute("data-branch").as_int()];
      ma += std::string(n.parent().attribute("id").value()) == "ma-branches";
    }
    regions = static_cast<int>(doc.select_nodes("//g[@id='voronoi-regions']/polygon").size());
    points = static_cast<int>(doc.select_nodes("//*[@data-branch-point]").size());
    CHECK(branches.size() == m.branches.size());
    for (const auto& [b, n] : branches) CHECK((b >= 0 && b < static_cast<int>(m.branches.size()) && n == 1));
    int medial = 0;
    for (const auto& b : m.branches) medial += !b.voronoi_edge;
    CHECK(ma == medial);
    CHECK(regions == static_cast<int>(m.regions.size()));
    CHECK(points == static_cast<int>(m.branch_points.size()));
    CHECK(doc.select_nodes("//g[@id='boundary']/path").size() == 1);
    CHECK(doc.select_node("//g[@id='legend']"));
  }
}

TEST_CASE("mat io: an axis with an error is refused, not written") {
  MedialAxis bad;
  bad.error = "region of element 3 is open";
  CHECK_THROWS_AS(io::matToJson({bad}, "x", 170), std::invalid_argument);
  CHECK_THROWS_AS(io::matToSvg({bad}, "x"), std::invalid_argument);
}

TEST_CASE("mat io: writeFile replaces the file whole and leaves nothing behind on failure") {
  const auto dir = std::filesystem::temp_directory_path() / ("matmesh-mat-io-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "out.json").string();
  io::writeFile(path, "first");
  io::writeFile(path, "second");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == "second");
  CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);
  const std::string missing = (dir / "no-such-dir" / "out.json").string();
  CHECK_THROWS_AS(io::writeFile(missing, "x"), io::Error);
  CHECK_FALSE(std::filesystem::exists(missing));
  std::filesystem::remove_all(dir);
}

TEST_CASE("mat io: writeStreamedFile leaves neither file nor .part when the writer throws, keeps the old one") {
  const auto dir = std::filesystem::temp_directory_path() / ("matmesh-mat-stream-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "out.json").string();
  io::writeStreamedFile(path, [](std::ostream& out) { out << "whole"; });
  CHECK_THROWS_AS(io::writeStreamedFile(path,
                                        [](std::ostream& out) {
                                          out << "half";
                                          throw std::invalid_argument("stop");
                                        }),
                  std::invalid_argument);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == "whole");
  CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);
  std::filesystem::remove_all(dir);
}
