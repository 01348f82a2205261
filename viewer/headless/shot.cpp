// Off-screen frames through the Viewer (shot.hpp).
#include "headless/shot.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <matmesh/io.hpp>

#include "app/ui_context.hpp"
#include "app/viewer.hpp"
#include "headless/offscreen.hpp"
#include "render/gl.hpp"

namespace matmesh::viewer {

Shot renderShot(const ShotOptions& o) {
  OffscreenContext context(o.width, o.height);
  UiContext ui(1.0f, 1.0f);
  ViewerConfig config;
  config.panels = o.panels;
  config.hidden_layers = o.hidden_layers;
  config.assets_dir = o.assets_dir;
  config.stage = o.stage;
  config.offset = o.offset;
  Viewer viewer(config);
  if (!o.input.empty()) {
    if (!viewer.open(o.input)) throw io::Error(viewer.state().load_error);
  } else {
    viewer.show(o.regions, "shape");
  }
  if (o.draw_mode) viewer.startDrawing(false);

  Shot shot;
  double later_ms = 0.0;
  const int frames = o.script.empty() ? o.frames : std::max(o.frames, int(o.script.size()) + 3);
  for (int frame = 0; frame < frames; ++frame) {
    if (frame > 0) viewer.waitForMedialAxis();
    const auto t0 = std::chrono::steady_clock::now();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = {float(o.width), float(o.height)};
    io.DisplayFramebufferScale = {1.0f, 1.0f};
    io.DeltaTime = 1.0f / 60.0f;  // fixed: a frame's picture must not depend on the machine's speed
    FrameInput in;
    if (frame >= 1 && size_t(frame - 1) < o.script.size())
      in = o.script[size_t(frame - 1)];
    else if (!o.script.empty() && frame > 1)
      in.mouse = o.script.back().mouse;
    io.MousePos = in.mouse.x < 0 ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(float(in.mouse.x), float(in.mouse.y));
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.buttons[b];
    io.MouseWheel = in.wheel;
    for (bool& k : io.KeysDown) k = false;
    for (int k : in.keys) io.KeysDown[k] = true;
    io.KeyCtrl = in.ctrl;
    io.KeyShift = in.shift;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    viewer.frame();
    viewer.render();
    if (frame == frames - 1)
      shot.image = readFramebuffer(o.width, o.height);
    else
      glFinish();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (frame == 0)
      shot.first_frame_ms = ms;
    else
      later_ms += ms;
  }
  shot.steady_frame_ms = frames > 1 ? later_ms / (frames - 1) : shot.first_frame_ms;
  const ViewerState& s = viewer.state();
  shot.camera = s.camera;
  shot.regions = s.doc.regions;
  shot.hovered = s.hovered;
  shot.selected = s.selected;
  shot.draft = s.tool.draft();
  shot.check = s.check;
  if (s.mat) shot.domains = s.mat->domains;
  shot.mat_error = s.mat_error;
  shot.offset_h = s.offset_h;
  shot.contours = s.contours;
  shot.unknown_layers.assign(viewer.pendingHiddenLayers().begin(), viewer.pendingHiddenLayers().end());
  return shot;
}

}  // namespace matmesh::viewer
