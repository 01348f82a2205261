// Off-screen frames of one Viewer (session.hpp).
#include "headless/session.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cfloat>
#include <matmesh/io.hpp>

#include "render/gl.hpp"

namespace matmesh::viewer {
namespace {

ViewerConfig configOf(const ShotOptions& o) {
  ViewerConfig config;
  config.panels = o.panels;
  config.hidden_layers = o.hidden_layers;
  config.assets_dir = o.assets_dir;
  config.stage = o.stage;
  config.offset = o.offset;
  config.params = o.params;
  config.msh_version = o.msh_version;
  return config;
}

}  // namespace

HeadlessSession::HeadlessSession(const ShotOptions& o)
    : width_(o.width), height_(o.height), context_(o.width, o.height), ui_(1.0f, 1.0f), viewer_(configOf(o)) {
  if (!o.input.empty()) {
    if (!viewer_.open(o.input)) throw io::Error(viewer_.state().load_error);
  } else {
    viewer_.show(o.regions, "shape");
  }
  if (o.draw_mode) viewer_.startDrawing(false);
}

void HeadlessSession::frame(const FrameInput& in) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = {float(width_), float(height_)};
  io.DisplayFramebufferScale = {1.0f, 1.0f};
  io.DeltaTime = 1.0f / 60.0f;  // fixed: a frame's picture must not depend on the machine's speed
  io.MousePos = in.mouse.x < 0 ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(float(in.mouse.x), float(in.mouse.y));
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.buttons[b];
  io.MouseWheel = in.wheel;
  for (bool& k : io.KeysDown) k = false;
  for (int k : in.keys) io.KeysDown[k] = true;
  io.KeyCtrl = in.ctrl;
  io.KeyShift = in.shift;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  viewer_.frame();
  viewer_.render();
  glFinish();
}

}  // namespace matmesh::viewer
