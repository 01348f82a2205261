// Dear ImGui for both viewer binaries: the context (no imgui.ini, so every run starts with the same
// layout and screenshots are reproducible), the dark style and the font at the HiDPI scale, and the
// OpenGL3 renderer backend, which the build compiles with direct GL calls so it works under OSMesa as
// well as under libGL (TOOLCHAIN.md). The window adds the GLFW platform backend on top.
#pragma once

namespace matmesh::viewer {

class UiContext {
 public:
  /// `scale`: logical pixels to framebuffer pixels (the monitor's content scale, 1 on a plain
  /// screen); `framebuffer_scale`: framebuffer pixels per ImGui coordinate unit (2 on a macOS-style
  /// HiDPI window, 1 on X11 and off-screen). Needs a current GL 3.3 core context.
  UiContext(float scale, float framebuffer_scale);
  ~UiContext();
  UiContext(const UiContext&) = delete;
  UiContext& operator=(const UiContext&) = delete;
};

}  // namespace matmesh::viewer
