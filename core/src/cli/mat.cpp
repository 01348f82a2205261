// `matmesh mat INPUT -o OUT.json|OUT.svg`: the medial axis transform of every region of a file (Gursoy &
// Patrikalakis, section 3): branch points, MA branches with their radius function, Voronoi regions and
// offset stages, as JSON for programs or as an SVG picture (README, "matmesh mat").
#include "commands.hpp"

#include <matmesh/approximate.hpp>
#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>
#include <matmesh/mat_io.hpp>

#include <nlohmann/json.hpp>

#include <iostream>

namespace matmesh::cli {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Everything is computed and formatted before the output file is touched.
void runMat(const std::string& input, const std::string& output, const MatParams& params,
            double curve_tolerance) {
  const io::Loaded loaded = io::load(input);
  for (const auto& w : loaded.warnings) std::cerr << "warning: " << w << "\n";
  std::vector<MedialAxis> axes;
  for (size_t k = 0; k < loaded.regions.size(); ++k) {
    std::vector<Issue> issues;
    const Shape arcs = approximateCurves(loaded.regions[k], curve_tolerance, &issues);
    // Curves that come closer than the tolerance (a self-overlapping cusp in a font) stay invalid
    // however finely they are approximated.
    if (const std::string why = firstError(issues); !why.empty()) {
      throw io::Error(input + ": region " + std::to_string(k + 1) + " approximated by arcs: " + why);
    }
    axes.push_back(computeMedialAxis(arcs, params));
    if (!axes.back().error.empty()) {
      throw io::Error(input + ": medial axis of region " + std::to_string(k + 1) + ": " + axes.back().error);
    }
  }
  const std::string text = endsWith(output, ".svg")
                               ? io::matToSvg(axes, input)
                               : io::matToJson(axes, input, params.threshold_angle_deg).dump() + "\n";
  io::writeFile(output, text);
}

}  // namespace

void addMat(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "mat",
      "Write the medial axis transform (branch points, MA branches, radius function, Voronoi regions)");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto params = std::make_shared<MatParams>();
  auto tol = std::make_shared<double>(kDefaultCurveTolerance);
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
  cmd->add_option("--threshold-angle", params->threshold_angle_deg,
                  "Threshold angle TA in degrees: convex vertices up to TA (material angle) get an MA branch")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--curve-tolerance", *tol,
                  "Curve approximation tolerance, relative to the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->callback([=] {
    reportingErrors(*input, [&] { runMat(*input, *output, *params, *tol); });
  });
}

}  // namespace matmesh::cli
