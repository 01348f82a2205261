// matmesh-viewer-headless: `matmesh-viewer --headless [--screenshot OUT.png] [--size WxH] [--stage S]
// [--offset H] [mesh options of `matmesh mesh`] [--export-mesh OUT.msh|…] INPUT` renders the viewer's
// picture with OSMesa and no window system, and exports the mesh as the window's File menu does
// (matmesh-viewer execs this binary for --headless; see app/main_window.cpp for why there are two). Exit
// codes as the CLI's: 0 written, 1 bad input (one line "error: FILE: what, where") or a failed render or
// export, 2 bad usage.
#include <cstdlib>
#include <iostream>
#include <matmesh/io.hpp>

#include "app/files.hpp"
#include "app/options.hpp"
#include "headless/shot.hpp"

using namespace matmesh::viewer;

int main(int argc, char** argv) {
  Options o;
  CLI::App cli{"matmesh-viewer-headless: render the viewer off-screen (what matmesh-viewer --headless runs)"};
  addOptions(cli, o);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  if (o.screenshot.empty() && o.export_mesh.empty()) {
    std::cerr
        << "matmesh-viewer --headless: --screenshot OUT.png or --export-mesh OUT is required (there is no "
           "window to show)\n";
    return 2;
  }
  ShotOptions shot_options;
  shot_options.input = o.input;
  shot_options.width = o.width;
  shot_options.height = o.height;
  shot_options.frames = o.frames;
  shot_options.panels = o.panels;
  shot_options.hidden_layers = o.hidden;
  shot_options.stage = parseStage(o.stage).value_or(Stage::Shape);  // CLI11 checked the name
  shot_options.offset = o.offset;
  shot_options.params = o.params;
  shot_options.msh_version = o.msh_version;
  shot_options.export_mesh = o.export_mesh;
  shot_options.coarse = o.coarse;
  shot_options.assets_dir = MATMESH_ASSETS_DIR;
  if (const char* assets = std::getenv("MATMESH_ASSETS"); assets && *assets) shot_options.assets_dir = assets;
  if (shot_options.input.empty()) {
    const auto samples = listShapeFiles(shot_options.assets_dir);
    if (samples.empty()) {
      std::cerr << "matmesh-viewer --headless: no INPUT given and no sample in " << shot_options.assets_dir
                << "\n";
      return 2;
    }
    shot_options.input = samples.front();
  }
  try {
    const Shot shot = renderShot(shot_options);
    if (!shot.unknown_layers.empty()) {
      std::cerr << "matmesh-viewer --headless: --hide: no layer named \"" << shot.unknown_layers.front()
                << "\"\n";
      return 2;
    }
    if (!shot.export_error.empty()) {
      std::cerr << "error: " << shot.export_error << "\n";
      return 1;
    }
    if (!o.screenshot.empty()) writePng(shot.image, o.screenshot);
    if (o.timing)
      std::cout << o.width << "x" << o.height << ": first frame " << shot.first_frame_ms << " ms, steady "
                << shot.steady_frame_ms << " ms/frame over " << o.frames - 1 << " frames\n";
  } catch (const matmesh::io::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "matmesh-viewer --headless: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
