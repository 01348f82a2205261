// `matmesh info INPUT [--json]`: regions, loops, element counts before and after curve approximation,
// area, bounding box, validity: the pipeline's preparation stage (pipeline.hpp), reported.
#include "commands.hpp"

#include <matmesh/pipeline.hpp>

#include <nlohmann/json.hpp>

#include <iostream>

namespace matmesh::cli {
namespace {

struct Counts {
  size_t line = 0, arc = 0, curve = 0;
  void add(const Loop& l) {
    for (const auto& e : l.elements) {
      switch (kindOf(e)) {
        case ElementKind::Line: ++line; break;
        case ElementKind::Arc: ++arc; break;
        case ElementKind::Curve: ++curve; break;
      }
    }
  }
  void add(const Shape& s) {
    add(s.outer);
    for (const auto& h : s.holes) add(h);
  }
  nlohmann::json json() const { return {{"line", line}, {"arc", arc}, {"curve", curve}}; }
};

void runInfo(const std::string& input, bool as_json, double curve_tolerance) {
  pipeline::Params params;
  params.prepare.tolerances.curve = curve_tolerance;
  params.until = pipeline::Stage::Prepare;
  const pipeline::Result prepared = pipeline::run({input}, params);
  if (!report(prepared)) return;
  nlohmann::json out;
  out["file"] = input;
  out["regions"] = nlohmann::json::array();
  double total = 0;
  for (const pipeline::Region& region : prepared.regions) {
    const Shape& r = region.input;
    Counts before, after;
    before.add(r);
    after.add(region.shape);
    const Box b = r.boundingBox();
    const double area = r.area();
    total += area;
    out["regions"].push_back({{"holes", r.holes.size()},
                              {"area", area},
                              {"perimeter", r.perimeter()},
                              {"elements", before.json()},
                              {"approximated", after.json()},
                              {"bbox", {b.min.x, b.min.y, b.max.x, b.max.y}}});
  }
  out["area"] = total;
  out["valid"] = true;
  if (as_json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout.precision(12);
  std::cout << input << ": " << prepared.regions.size() << " region(s), area " << total << ", valid\n";
  size_t i = 0;
  for (const auto& r : out["regions"]) {
    const auto& e = r["elements"];
    const auto& a = r["approximated"];
    std::cout << "  region " << ++i << ": " << r["holes"].get<size_t>() << " hole(s), area "
              << r["area"].get<double>() << ", elements " << e["line"] << " line / " << e["arc"] << " arc / "
              << e["curve"] << " curve, approximated " << a["line"] << " line / " << a["arc"] << " arc, bbox ["
              << r["bbox"][0] << ", " << r["bbox"][1] << "] - [" << r["bbox"][2] << ", " << r["bbox"][3]
              << "]\n";
  }
}

}  // namespace


void addInfo(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Describe the regions of a shape file and check that it is valid");
  auto input = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  auto tol = std::make_shared<double>(kDefaultCurveTolerance);
  cmd->add_option("INPUT", *input, "Shape file (.svg, .dxf, .poly, .json)")->required();
  cmd->add_flag("--json", *as_json, "Print one JSON object");
  cmd->add_option("--curve-tolerance", *tol, "Curve approximation tolerance, relative to the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->callback([=] {
    reportingErrors(*input, [&] { runInfo(*input, *as_json, *tol); });
  });
}

}  // namespace matmesh::cli
