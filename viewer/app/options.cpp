// Command-line options of both viewer binaries (options.hpp).
#include "app/options.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <regex>

#include "scene/stage.hpp"

namespace matmesh::viewer {

void addOptions(CLI::App& app, Options& o) {
  app.add_option("INPUT", o.input,
                 "Shape file (.json .svg .dxf .poly); default: the first sample in assets/");
  app.add_flag("--headless", o.headless,
               "Render off-screen with OSMesa (no window system); needs --screenshot");
  app.add_option("--screenshot", o.screenshot, "Write the frame to this PNG file and exit");
  // Given once or twice (a frame size and a size factor), as `--size WxH --size F`.
  const auto size = [&o](const std::string& s) {
    // A number is `matmesh mesh`'s --size F; WxH the frame size.
    char* end = nullptr;
    const double f = std::strtod(s.c_str(), &end);
    if (!s.empty() && *end == '\0') {
      if (!(f > 0) || !std::isfinite(f))
        throw CLI::ValidationError("--size", "the size factor F must be a positive number");
      o.params.mesh.size = f;
      return;
    }
    int w = 0, h = 0;
    char x = 0, rest = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < 16 ||
        h < 16 || w > 16384 || h > 16384)
      throw CLI::ValidationError("--size", "expected WxH with 16 <= W, H <= 16384, e.g. 1280x800, or F");
    o.width = w;
    o.height = h;
  };
  app.add_option_function<std::vector<std::string>>(
         "--size",
         [size](const std::vector<std::string>& values) {
           for (const std::string& v : values) size(v);
         },
         "Frame size in pixels, WxH (default 1280x800); or a number F: node spacing as a fraction of the "
         "radius function (matmesh mesh --size, default 0.5)")
      ->type_name("WxH|F")
      ->allow_extra_args(false);
  std::vector<std::string> stages;
  for (Stage s : kAllStages) stages.push_back(stageName(s));
  app.add_option("--stage", o.stage, "Stage to show")->check(CLI::IsMember(stages))->capture_default_str();
  app.add_option("--offset", o.offset,
                 "Offset distance h of the offsets stage (default: a third of the largest radius)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("H");
  app.add_option("--frames", o.frames, "Frames to render before the screenshot")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  app.add_flag("!--no-panels", o.panels, "Draw the canvas only, without panels (golden images)");
  app.add_option("--hide", o.hidden, "Start with this layer hidden (repeatable), e.g. --hide \"Region fill\"")
      ->type_name("LAYER")
      ->allow_extra_args(false);  // one name per --hide, so INPUT after it stays INPUT
  app.add_flag("--timing", o.timing, "Print the first and the steady frame time (headless)");

  // `matmesh mesh`'s options, by its names, ranges and defaults (core/src/cli/mesh.cpp).
  pipeline::Params& p = o.params;
  app.add_option("--max-size", p.mesh.max_size, "Absolute upper bound H on the edge length (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--threshold-angle", p.mat.threshold_angle_deg,
                 "Threshold angle TA in degrees: convex vertices up to TA (material angle) get an MA branch")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  app.add_option("--max-aspect", p.decompose.max_aspect,
                 "Aspect ratio AR above which a narrow triangular subdomain is reshaped or removed")
      ->capture_default_str()
      ->check(CLI::Range(1.0, std::numeric_limits<double>::max()));
  app.add_option("--short-branch", p.decompose.short_branch,
                 "Ratio R of branch length to its largest radius below which an MA branch is short")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--smooth", p.mesh.smooth, "Smoothing passes (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--curve-tolerance", p.prepare.tolerances.curve,
                 "Curve approximation tolerance, relative to the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  static const std::regex loop_element(R"((\d{1,9})(?::(\d{1,9}))?)");
  app.add_option("--refine-near", o.refine_near,
                 "Refine around boundary loop LOOP (0 the outer loop, k hole k) or one of its elements "
                 "(numbered from 0 as in `matmesh mat`), in every region; repeatable")
      ->type_name("LOOP[:ELEMENT]")
      ->allow_extra_args(false)
      ->check(CLI::Validator(
          [](std::string& s) {
            return std::regex_match(s, loop_element)
                       ? std::string()
                       : "expected LOOP or LOOP:ELEMENT (0 the outer loop, k hole k)";
          },
          "LOOP[:ELEMENT]"));
  app.add_option("--refine-factor", o.refine_factor,
                 "Edge length near a --refine-near target, as a fraction of the mesh's there")
      ->capture_default_str()
      ->check(CLI::Range(std::nextafter(0.0, 1.0), std::nextafter(1.0, 0.0)));
  // The targets once every option is read (--refine-factor may come after them).
  app.final_callback([&o] {
    for (const std::string& text : o.refine_near) {
      std::smatch m;
      std::regex_match(text, m, loop_element);
      o.params.mesh.refine.push_back(
          {std::stoi(m[1].str()), m[2].matched ? std::stoi(m[2].str()) : -1, Box{}, o.refine_factor});
    }
  });
  app.add_option(
         "--export-mesh", o.export_mesh,
         "Write the mesh as File > Export does (as `matmesh mesh -o OUT` with the same options) and exit")
      ->check(CLI::Validator(
          [](std::string& s) {
            return io::isMeshExtension(s)
                       ? std::string()
                       : "the mesh file must end in .msh, .vtu, .obj, .node, .svg or .json";
          },
          "OUT.msh|.vtu|.obj|.node|.svg|.json"));
  app.add_flag("--coarse", o.coarse, "--export-mesh writes the coarse mesh (the subdomains) instead");
  app.add_option("--msh-version", o.msh_version, "Gmsh file version of .msh output")
      ->capture_default_str()
      ->check(CLI::IsMember({"4.1", "2.2"}));
}

}  // namespace matmesh::viewer
