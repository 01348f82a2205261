// Off-screen frames through the Viewer (shot.hpp).
#include "headless/shot.hpp"

#include <algorithm>
#include <chrono>

#include "headless/session.hpp"

namespace matmesh::viewer {

Shot renderShot(const ShotOptions& o) {
  HeadlessSession session(o);
  Shot shot;
  double later_ms = 0.0;
  const int frames = o.script.empty() ? o.frames : std::max(o.frames, int(o.script.size()) + 3);
  for (int frame = 0; frame < frames; ++frame) {
    if (frame > 0) session.viewer().waitForPipeline();
    const auto t0 = std::chrono::steady_clock::now();
    FrameInput in;
    if (frame >= 1 && size_t(frame - 1) < o.script.size())
      in = o.script[size_t(frame - 1)];
    else if (!o.script.empty() && frame > 1)
      in.mouse = o.script.back().mouse;
    session.frame(in);
    if (frame == frames - 1) shot.image = session.capture();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (frame == 0)
      shot.first_frame_ms = ms;
    else
      later_ms += ms;
  }
  shot.steady_frame_ms = frames > 1 ? later_ms / (frames - 1) : shot.first_frame_ms;
  const ViewerState& s = session.state();
  shot.camera = s.camera;
  shot.regions = s.doc.regions;
  shot.hovered = s.hovered;
  shot.selected = s.selected;
  shot.draft = s.tool.draft();
  shot.check = s.check;
  if (s.mat) shot.domains = s.mat->domains();
  shot.mat_error = s.mat_error;
  shot.offset_h = s.offset_h;
  shot.contours = s.contours;
  shot.mesh_summary = s.mesh_summary;
  if (!o.export_mesh.empty() && !session.viewer().exportMesh(o.export_mesh, o.coarse))
    shot.export_error = s.message.text;
  const auto& unknown = session.viewer().pendingHiddenLayers();
  shot.unknown_layers.assign(unknown.begin(), unknown.end());
  return shot;
}

}  // namespace matmesh::viewer
