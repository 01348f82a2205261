// `matmesh mat INPUT -o OUT.json|OUT.svg`: the medial axis transform of every region of a file (Gursoy &
// Patrikalakis, section 3): branch points, MA branches with their radius function, Voronoi regions and
// offset stages, as JSON for programs or as an SVG picture (README, "matmesh mat").
#include "commands.hpp"

#include <matmesh/mat_io.hpp>
#include <matmesh/pipeline.hpp>

#include <nlohmann/json.hpp>

#include <iostream>

namespace matmesh::cli {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Everything is computed and formatted before the output file is touched.
void runMat(const std::string& input, const std::string& output, const pipeline::Params& params) {
  pipeline::Result r = pipeline::run({input}, params);
  if (!report(r)) return;
  std::vector<MedialAxis> axes;
  for (pipeline::Region& region : r.regions) axes.push_back(std::move(region.axis));
  const std::string text = endsWith(output, ".svg")
                               ? io::matToSvg(axes, input)
                               : io::matToJson(axes, input, params.mat.threshold_angle_deg).dump() + "\n";
  io::writeFile(output, text);
}

}  // namespace

void addMat(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "mat",
      "Write the medial axis transform (branch points, MA branches, radius function, Voronoi regions)");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto params = std::make_shared<pipeline::Params>();
  params->until = pipeline::Stage::Mat;
  const CLI::Validator json_or_svg(
      [](std::string& s) {
        return endsWith(s, ".json") || endsWith(s, ".svg") ? std::string()
                                                           : "OUTPUT must end in .json or .svg";
      },
      "OUT.json|OUT.svg");
  cmd->add_option("INPUT", *input, "Shape file (.svg, .dxf, .poly, .json)")->required();
  cmd->add_option("-o,--output", *output, "Output: .json (data) or .svg (picture)")
      ->required()
      ->check(json_or_svg);
  cmd->add_option("--threshold-angle", params->mat.threshold_angle_deg,
                  "Threshold angle TA in degrees: convex vertices up to TA (material angle) get an MA branch")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--curve-tolerance", params->prepare.tolerances.curve,
                  "Curve approximation tolerance, relative to the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->callback([=] { reportingErrors(*input, [&] { runMat(*input, *output, *params); }); });
}

}  // namespace matmesh::cli
