// The streamed medial axis JSON (io::writeMatJson) against the document as nlohmann::json's tree wrote it
// before the writer streamed: that DOM builder is kept here, unchanged, as the oracle, and the two must
// agree byte for byte on polygons, arcs, holes, closed branches, several domains and awkward file names.
// --samples ends and none are checked as the same document with the samples cut.
#include <matmesh/mat.hpp>
#include <matmesh/mat_io.hpp>
#include <matmesh/mat_sample.hpp>

#include "test_util.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

using namespace matmesh;
using nlohmann::json;

namespace {

const char* elementName(MatElement::Kind k) {
  switch (k) {
    case MatElement::Kind::Line: return "line";
    case MatElement::Kind::Arc: return "arc";
    case MatElement::Kind::ReflexVertex: return "reflex_vertex";
  }
  return "?";
}

const char* pointName(BranchPoint::Kind k) {
  static const char* names[] = {"initial", "intermediate", "final", "convex_vertex", "boundary_vertex"};
  return names[static_cast<int>(k)];
}

json point(Vec2 p) { return json::array({p.x, p.y}); }

template <class Ids>
json shifted(const Ids& ids, int offset) {
  json out = json::array();
  for (int i : ids) out.push_back(i + offset);
  return out;
}

// io::matToJson as it was when it built the tree (main at 6dec1b5).
json domDocument(const std::vector<MedialAxis>& domains, const std::string& file, double threshold_angle_deg) {
  json elements = json::array(), points = json::array(), branches = json::array(), regions = json::array();
  struct Stage {
    double h;
    int domain;
    json branch_points;
  };
  std::vector<Stage> stages;
  int e0 = 0, p0 = 0, b0 = 0;
  for (int d = 0; d < static_cast<int>(domains.size()); ++d) {
    const MedialAxis& m = domains[d];
    const double tol = kMatSampleTolerance * boundingBox(m).diagonal();
    for (const auto& e : m.elements) {
      json j{{"kind", elementName(e.kind)},  {"domain", d},          {"loop", e.loop},
             {"element", e.element},      {"start", point(e.start)}, {"end", point(e.end)}};
      if (e.kind == MatElement::Kind::Arc) {
        j["center"] = point(e.center);
        j["radius"] = e.radius;
        j["ccw"] = e.ccw;
      }
      elements.push_back(std::move(j));
    }
    for (const auto& p : m.branch_points) {
      points.push_back({{"kind", pointName(p.kind)},
                        {"domain", d},
                        {"x", p.position.x},
                        {"y", p.position.y},
                        {"h", p.h},
                        {"elements", shifted(p.elements, e0)},
                        {"branches", shifted(p.branches, b0)}});
    }
    for (int i = 0; i < static_cast<int>(m.branches.size()); ++i) {
      const MaBranch& b = m.branches[i];
      json samples = json::array();
      for (const auto& s : sampleBranch(m, i, tol)) samples.push_back(json::array({s.x, s.y, s.z}));
      branches.push_back({{"domain", d},
                          {"elements", json::array({b.element_a + e0, b.element_b + e0})},
                          {"curve", kindName(b.curve.kind)},
                          {"voronoi_edge", b.voronoi_edge},
                          {"start", b.start < 0 ? -1 : b.start + p0},
                          {"end", b.end < 0 ? -1 : b.end + p0},
                          {"samples", std::move(samples)}});
    }
    for (int r = 0; r < static_cast<int>(m.regions.size()); ++r) {
      json boundary = json::array();
      for (Vec2 p : sampleRegion(m, r, tol)) boundary.push_back(point(p));
      regions.push_back(
          {{"domain", d}, {"element", m.regions[r].element + e0}, {"boundary", std::move(boundary)}});
    }
    for (const auto& s : m.stages) stages.push_back({s.h, d, shifted(s.branch_points, p0)});
    e0 += static_cast<int>(m.elements.size());
    p0 += static_cast<int>(m.branch_points.size());
    b0 += static_cast<int>(m.branches.size());
  }
  std::stable_sort(stages.begin(), stages.end(), [](const Stage& a, const Stage& b) { return a.h < b.h; });
  json stage_list = json::array();
  for (auto& s : stages)
    stage_list.push_back({{"h", s.h}, {"domain", s.domain}, {"branch_points", std::move(s.branch_points)}});
  return {{"format", "matmesh-mat"},
          {"version", 1},
          {"file", file},
          {"threshold_angle", threshold_angle_deg},
          {"elements", std::move(elements)},
          {"branch_points", std::move(points)},
          {"branches", std::move(branches)},
          {"regions", std::move(regions)},
          {"stages", std::move(stage_list)}};
}

std::string streamed(const std::vector<MedialAxis>& domains, const std::string& file, double ta,
                     io::MatSamples samples = io::MatSamples::Full) {
  std::ostringstream out;
  io::writeMatJson(out, domains, file, ta, samples);
  return out.str();
}

MedialAxis axisOf(const Shape& s, double ta = 170) {
  MatParams params;
  params.threshold_angle_deg = ta;
  MedialAxis m = computeMedialAxis(s, params);
  REQUIRE(test::axisProblems(m) == "");
  return m;
}

struct Case {
  const char* name;
  std::vector<Shape> domains;
};

std::vector<Case> cases() {
  std::mt19937 rng(19);
  const Shape slot{Loop{{Line{{0, 0}, {3, 0}}, Arc::fromBulge({3, 0}, {3, 1}, 1.0), Line{{3, 1}, {0, 1}},
                         Arc::fromBulge({0, 1}, {0, 0}, 1.0)}},
                   {}};
  return {
      {"empty drawing", {}},
      {"regular hexagon", {{test::regularPolygon({0, 0}, 1, 6), {}}}},
      {"random star of seed 19", {{test::polygon(test::randomStar(rng, 40, {0, 0}, 0.4, 1.0)), {}}}},
      {"square with two square holes",
       {{test::rectangle({0, 0}, {4, 3}),
         {test::rectangle({0.5, 0.5}, {1.5, 1.5}).reversed(), test::rectangle({2.2, 1}, {3.4, 2.5}).reversed()}}}},
      {"washer: circle in circle, a closed branch", {{test::circle({0, 0}, 2), {test::circle({0, 0}, 1, false)}}}},
      {"slot of lines and half circles", {slot}},
      {"two domains, one with an off-centre round hole",
       {{test::rectangle({0, 0}, {2, 1}), {}},
        {test::rectangle({3, 0}, {6, 3}), {test::circle({4.2, 1.3}, 0.5, false)}}}},
  };
}

}  // namespace

TEST_CASE("mat json stream: the same bytes as the tree's dump on every shape, at TA 170 and 180") {
  for (const auto& c : cases()) {
    for (double ta : {170.0, 180.0}) {
      CAPTURE(c.name);
      CAPTURE(ta);
      std::vector<MedialAxis> axes;
      for (const Shape& s : c.domains) axes.push_back(axisOf(s, ta));
      const std::string expected = domDocument(axes, c.name, ta).dump() + "\n";
      const std::string got = streamed(axes, c.name, ta);
      CHECK(got.size() == expected.size());
      CHECK(got == expected);
      // The tree the viewer exports is the stream's text read back: its dump is the same text.
      CHECK(io::matToJson(axes, c.name, ta).dump() + "\n" == expected);
    }
  }
}

TEST_CASE("mat json stream: file names are escaped as json escapes them, invalid UTF-8 refused alike") {
  const std::vector<MedialAxis> axes{axisOf({test::rectangle({0, 0}, {2, 1}), {}})};
  for (const std::string name : {"a \"quoted\" \\ name", "tab\tnew line\nbell\x07", "Zürich/формы.svg", ""}) {
    CAPTURE(name);
    CHECK(streamed(axes, name, 170) == domDocument(axes, name, 170).dump() + "\n");
  }
  CHECK_THROWS_AS(streamed(axes, "bad \xff byte", 170), json::type_error);
  CHECK_THROWS_AS(domDocument(axes, "bad \xff byte", 170).dump(), json::type_error);
}

TEST_CASE("mat json stream: --samples ends keeps each branch's two branch points, none drops the key") {
  for (const auto& c : cases()) {
    CAPTURE(c.name);
    std::vector<MedialAxis> axes;
    for (const Shape& s : c.domains) axes.push_back(axisOf(s));
    json ends = domDocument(axes, c.name, 170), none = ends;
    for (auto& b : ends["branches"]) b["samples"] = json::array({b["samples"].front(), b["samples"].back()});
    for (auto& b : none["branches"]) b.erase("samples");
    CHECK(streamed(axes, c.name, 170, io::MatSamples::Ends) == ends.dump() + "\n");
    CHECK(streamed(axes, c.name, 170, io::MatSamples::None) == none.dump() + "\n");
  }
}

TEST_CASE("mat json stream: an axis with an error is refused before anything is written") {
  MedialAxis bad;
  bad.error = "region of element 3 is open";
  std::ostringstream out;
  CHECK_THROWS_AS(io::writeMatJson(out, {bad}, "x", 170), std::invalid_argument);
  CHECK(out.str().empty());
}
