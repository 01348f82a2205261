// A viewer driven off-screen one frame at a time: an OSMesa context, ImGui and a Viewer, with each
// frame's input set by hand as the window's platform would report it and a fixed time step, so a frame's
// picture never depends on the machine's speed. renderShot runs its frames through it; the benchmarks
// and the tests that change the viewer between frames (a new threshold angle) drive it directly.
#pragma once

#include "app/ui_context.hpp"
#include "app/viewer.hpp"
#include "headless/offscreen.hpp"
#include "headless/shot.hpp"

namespace matmesh::viewer {

class HeadlessSession {
 public:
  /// A context of the options' size and a Viewer with their panels, hidden layers, samples, stage and
  /// offset, showing their input file (throws io::Error with the reader's message when it does not
  /// load) or else their regions, in draw mode when they ask. The options' frames and script are the
  /// caller's to run.
  explicit HeadlessSession(const ShotOptions& options);

  Viewer& viewer() { return viewer_; }
  const ViewerState& state() const { return viewer_.state(); }

  /// One frame as the window draws it: ImGui's io from `in`, Viewer::frame and Viewer::render, then
  /// glFinish, which is what the window's buffer swap waits for. It does not wait for the pipeline.
  void frame(const FrameInput& in = {});
  /// The picture of the last frame (a read-back, which the window never pays).
  Image capture() const { return readFramebuffer(width_, height_); }

 private:
  int width_, height_;
  OffscreenContext context_;
  UiContext ui_;
  Viewer viewer_;
};

}  // namespace matmesh::viewer
