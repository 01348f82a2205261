// ImGui set-up (ui_context.hpp).
#include "app/ui_context.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <stdexcept>

namespace matmesh::viewer {

UiContext::UiContext(float scale, float framebuffer_scale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.ScaleAllSizes(scale / framebuffer_scale);
  // The font is rasterised at framebuffer resolution and shown at 1/framebuffer_scale, sharp on HiDPI.
  ImFontConfig font;
  font.SizePixels = 13.0f * scale;
  io.Fonts->AddFontDefault(&font);
  io.FontGlobalScale = 1.0f / framebuffer_scale;
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext();
    throw std::runtime_error("the ImGui OpenGL3 backend did not start");
  }
}

UiContext::~UiContext() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

}  // namespace matmesh::viewer
