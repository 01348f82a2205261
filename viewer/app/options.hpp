// The command line shared by `matmesh-viewer` (window) and `matmesh-viewer-headless` (OSMesa), so the
// window can hand `--headless` runs over to the headless binary with the arguments unchanged.
#pragma once

#include <CLI/CLI.hpp>
#include <matmesh/mesh_io.hpp>
#include <matmesh/pipeline.hpp>
#include <string>
#include <vector>

namespace matmesh::viewer {

struct Options {
  std::string input;                // shape file; none opens the first shipped sample (assets/)
  bool headless = false;            // --headless: render with OSMesa, no window system
  std::string screenshot;           // --screenshot OUT.png: write the last frame and exit
  int width = 1280, height = 800;   // --size WxH: window or off-screen frame size, pixels
  std::string stage = "shape";      // --stage: what to show (stage.hpp's names)
  double offset = -1.0;             // --offset H: the offset distance of the offsets stage (< 0: a third
                                    //   of the largest radius)
  int frames = 3;                   // --frames N: frames rendered before the screenshot (>= 2: ImGui's
                                    //   first frame lacks its resize grips, TOOLCHAIN.md)
  bool panels = true;               // --no-panels: the canvas alone (golden images)
  std::vector<std::string> hidden;  // --hide LAYER (repeatable): layers to start hidden
  bool timing = false;              // --timing: print first and steady frame times (headless)
  // The options of `matmesh mesh` by the same names and defaults: --threshold-angle, --max-aspect,
  // --short-branch, --size F (a number; WxH is the frame size), --max-size, --smooth, --curve-tolerance.
  pipeline::Params params;
  std::vector<std::string> refine_near;          // --refine-near LOOP[:ELEMENT] (repeatable), into params
  double refine_factor = RefineTarget{}.factor;  // --refine-factor, of every --refine-near target
  std::string export_mesh;  // --export-mesh OUT.msh|.vtu|…: write what File > Export writes, and exit
  bool coarse = false;      // --coarse: export the coarse mesh (the subdomains) instead
  std::string msh_version = io::MeshWriteOptions{}.msh_version;  // --msh-version 4.1|2.2
};

/// Declares the options above on `app`.
void addOptions(CLI::App& app, Options& options);

}  // namespace matmesh::viewer
