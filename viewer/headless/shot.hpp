// One off-screen picture of the viewer: the same Viewer frames as the window, driven without a window
// system through a HeadlessSession (session.hpp: ImGui's io filled by hand, a fixed time step). Used by
// matmesh-viewer-headless and, in process, by the golden-image tests.
#pragma once

#include <matmesh/mesh_io.hpp>
#include <matmesh/pipeline.hpp>
#include <matmesh/shape.hpp>
#include <string>
#include <vector>

#include "render/image.hpp"
#include "scene/camera.hpp"
#include "scene/draft.hpp"
#include "scene/mat_domain.hpp"
#include "scene/mesh_layers.hpp"
#include "scene/scene.hpp"
#include "scene/stage.hpp"

namespace matmesh::viewer {

/// The pointer and keyboard during one frame, as the window's platform would report them.
struct FrameInput {
  Vec2 mouse{-1.0};  // pixels from the top left (ImGui floors them); negative: no pointer
  bool buttons[3] = {false, false, false};  // left, right, middle held
  float wheel = 0.0f;                       // notches, positive away from the user (zoom in)
  std::vector<int> keys;                    // held keys (app/keys.hpp; letters as 'A'..'Z')
  bool ctrl = false, shift = false;
};

struct ShotOptions {
  std::string input;                       // shape file; "" shows `regions` instead
  std::vector<Shape> regions;              // regions from code (tests)
  int width = 1280, height = 800;          // pixels
  int frames = 3;                          // rendered before the capture, >= 2 (TOOLCHAIN.md)
  bool panels = true;                      // false: the canvas alone
  std::vector<std::string> hidden_layers;  // layers hidden from the start
  std::string assets_dir;                  // samples listed in the menus ("" none)
  std::vector<FrameInput> script;          // input of frames 1, 2, … (frame 0 has none: the first
                                           //   frame lays out the panels); two frames with the last
                                           //   pointer and no buttons follow before the capture
  bool draw_mode = false;                  // start in draw mode on a new drawing
  Stage stage = Stage::Shape;              // the stage shown
  double offset = -1.0;                    // h of the offsets stage; < 0: a third of the largest radius
  pipeline::Params params;                 // the pipeline's parameters (the mesh options)
  std::string msh_version = io::MeshWriteOptions{}.msh_version;
  std::string export_mesh;  // after the frames, File > Export the mesh to this file ("" none)
  bool coarse = false;      // export the coarse mesh instead
};

struct Shot {
  Image image;
  Camera camera;                            // how world points map to the image's pixels
  double first_frame_ms = 0.0;              // includes shader compilation
  double steady_frame_ms = 0.0;             // mean of the later frames (frame, render, glFinish, read-back)
  std::vector<std::string> unknown_layers;  // hidden_layers that named no layer
  // What the frames left behind, for tests of gestures.
  std::vector<Shape> regions;
  PickId hovered, selected;
  Draft draft;
  DraftCheck check;
  std::vector<MatDomain> domains;  // the pipeline's results on show (empty in the shape stage)
  std::string mat_error;
  double offset_h = -1.0;
  int contours = 0;
  MeshSummary mesh_summary;  // the mesh stage's
  std::string export_error;  // the export's error line when it failed ("" when written or not asked)
};

/// Renders `frames` frames and captures the last, then exports the mesh when asked. Before every frame it
/// waits for the pipeline worker, so the stages' pictures do not depend on the machine's speed. Throws
/// io::Error when the input does not load (its message is the reader's), std::runtime_error when OSMesa or a
/// shader fails.
Shot renderShot(const ShotOptions& options);

}  // namespace matmesh::viewer
