// `matmesh mat INPUT -o OUT.json|OUT.svg`: the medial axis transform of every region of a file (Gursoy &
// Patrikalakis, section 3): branch points, MA branches with their radius function, Voronoi regions and
// offset stages, as JSON for programs or as an SVG picture (README, "matmesh mat").
#include "commands.hpp"

#include <matmesh/mat_io.hpp>
#include <matmesh/pipeline.hpp>

#include <map>

namespace matmesh::cli {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

const std::map<std::string, io::MatSamples> kSampleNames{
    {"none", io::MatSamples::None}, {"ends", io::MatSamples::Ends}, {"full", io::MatSamples::Full}};

// Everything is computed before the output file is touched; the JSON is streamed to a temporary file
// that replaces the output only once it is whole.
void runMat(const std::string& input, const std::string& output, const pipeline::Params& params,
            io::MatSamples samples) {
  pipeline::Result r = pipeline::run({input}, params);
  if (!report(r)) return;
  std::vector<MedialAxis> axes;
  for (pipeline::Region& region : r.regions) axes.push_back(std::move(region.axis));
  if (endsWith(output, ".svg")) {
    io::writeFile(output, io::matToSvg(axes, input));
    return;
  }
  io::writeStreamedFile(output, [&](std::ostream& out) {
    io::writeMatJson(out, axes, input, params.mat.threshold_angle_deg, samples);
  });
}

}  // namespace

void addMat(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "mat",
      "Write the medial axis transform (branch points, MA branches, radius function, Voronoi regions)");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto params = std::make_shared<pipeline::Params>();
  auto samples = std::make_shared<io::MatSamples>(io::MatSamples::Full);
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
  cmd->add_option("--samples", *samples,
                  "Samples of each MA branch in .json output: full (the polyline), ends (its branch points "
                  "only) or none")
      ->transform(CLI::CheckedTransformer(kSampleNames))
      ->default_str("full");
  cmd->callback([=] { reportingErrors(*input, [&] { runMat(*input, *output, *params, *samples); }); });
}

}  // namespace matmesh::cli
