// Command-line options of both viewer binaries (options.hpp).
#include "app/options.hpp"

#include <cstdio>

#include "scene/stage.hpp"

namespace matmesh::viewer {

void addOptions(CLI::App& app, Options& o) {
  app.add_option("INPUT", o.input,
                 "Shape file (.json .svg .dxf .poly); default: the first sample in assets/");
  app.add_flag("--headless", o.headless,
               "Render off-screen with OSMesa (no window system); needs --screenshot");
  app.add_option("--screenshot", o.screenshot, "Write the frame to this PNG file and exit");
  app.add_option_function<std::string>(
         "--size",
         [&o](const std::string& s) {
           int w = 0, h = 0;
           char x = 0, rest = 0;
           if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') ||
               w < 16 || h < 16 || w > 16384 || h > 16384)
             throw CLI::ValidationError("--size", "expected WxH with 16 <= W, H <= 16384, e.g. 1280x800");
           o.width = w;
           o.height = h;
         },
         "Frame size in pixels, WxH (default 1280x800)")
      ->type_name("WxH");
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
}

}  // namespace matmesh::viewer
