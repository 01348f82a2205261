// matmesh-viewer: the interactive window (GLFW, OpenGL 3.3 core through libGL, Dear ImGui).
//
// `--headless` runs are handed to the sibling binary matmesh-viewer-headless with the same arguments.
// Why two binaries: libGL (GLVND) and libOSMesa export the same gl* symbols, and the dynamic linker
// binds each to the first library that has it, so one process cannot call GL directly on both; an
// OSMesa binary with libGL linked in renders black without any error (TOOLCHAIN.md). dlopen-ing OSMesa
// would need a table of function pointers for every GL call of the renderer and of ImGui's backend.
// Two small mains over the same libraries, one exec away, keep every GL call direct and both paths
// identical.
//
// `--screenshot OUT.png` here renders `--frames` frames in the real window, writes the last one and
// exits: the smoke test under Xvfb uses it.
// GLFW must not pull in <GL/gl.h>: the core-profile prototypes come from render/gl.hpp.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "app/options.hpp"
#include "app/recent_files.hpp"
#include "app/ui_context.hpp"
#include "app/viewer.hpp"

namespace fs = std::filesystem;
using namespace matmesh::viewer;

namespace {

std::string g_glfw_error;
std::vector<std::string> g_dropped;

int runHeadless(char** argv) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path headless =
      (ec ? fs::path(argv[0]).parent_path() : self.parent_path()) / "matmesh-viewer-headless";
  const std::string program = headless.string();
  argv[0] = const_cast<char*>(program.c_str());
  execv(program.c_str(), argv);
  std::cerr << "matmesh-viewer: cannot run " << program << ": " << std::strerror(errno) << "\n";
  return 2;
}

std::string windowTitle(const Viewer& v) {
  const std::string& name = v.state().doc.name;
  return name.empty() ? "matmesh" : "matmesh - " + name;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App cli{"matmesh-viewer: look at shapes and every stage of the medial-axis mesher"};
  addOptions(cli, o);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  if (o.headless || !o.export_mesh.empty()) return runHeadless(argv);  // an export needs no window

  glfwSetErrorCallback([](int code, const char* text) { g_glfw_error = std::to_string(code) + ": " + text; });
  if (!glfwInit()) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    std::cerr
        << "matmesh-viewer: no window system ("
        << (!(display && *display) && !(wayland && *wayland) ? "DISPLAY is not set"
                                                             : "GLFW error " + g_glfw_error)
        << "). To render without one: matmesh-viewer --headless --screenshot OUT.png [--size WxH] INPUT\n";
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);  // the renderer's even-odd fills
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "matmesh", nullptr, nullptr);
  if (!window) {
    std::cerr << "matmesh-viewer: cannot open an OpenGL 3.3 core window (GLFW error " << g_glfw_error
              << "). Try: matmesh-viewer --headless --screenshot OUT.png INPUT\n";
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  const bool shot = !o.screenshot.empty();
  glfwSwapInterval(shot ? 0 : 1);

  float scale_x = 1.0f, scale_y = 1.0f;
  glfwGetWindowContentScale(window, &scale_x, &scale_y);
  int win_w = 0, win_h = 0, fb_w = 0, fb_h = 0;
  glfwGetWindowSize(window, &win_w, &win_h);
  glfwGetFramebufferSize(window, &fb_w, &fb_h);
  const float fb_scale = win_w > 0 ? float(fb_w) / float(win_w) : 1.0f;

  int status = 0;
  {
    UiContext ui(scale_x, fb_scale);
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    glfwSetDropCallback(window, [](GLFWwindow*, int count, const char** paths) {
      for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
    });

    ViewerConfig config;
    config.panels = o.panels;
    config.hidden_layers = o.hidden;
    config.ui_scale = scale_x;
    config.recent_file = shot ? "" : RecentFiles::defaultFile();
    config.stage = parseStage(o.stage).value_or(Stage::Shape);  // CLI11 checked the name
    config.offset = o.offset;
    config.params = o.params;
    config.msh_version = o.msh_version;
    config.wake = [] { glfwPostEmptyEvent(); };  // a result is ready: draw it now
    config.assets_dir = MATMESH_ASSETS_DIR;
    if (const char* assets = std::getenv("MATMESH_ASSETS"); assets && *assets) config.assets_dir = assets;
    Viewer viewer(config);
    const auto& samples = viewer.state().samples;
    const std::string input = !o.input.empty() ? o.input : samples.empty() ? "" : samples.front();
    if (!input.empty() && !viewer.open(input) && shot) {
      std::cerr << "error: " << viewer.state().load_error << "\n";
      status = 1;
    }

    std::string title;
    for (int frame = 0; status == 0 && !glfwWindowShouldClose(window) && !viewer.state().quit; ++frame) {
      // Idle redraws are capped (events wake the loop at once), so an unchanged picture costs little;
      // playback, a result on its way and a flight draw every frame. A screenshot waits for the
      // pipeline, as the headless frames do, so it shows the stage asked for.
      if (shot) {
        glfwPollEvents();
        viewer.waitForPipeline();
      } else if (viewer.animating()) {
        glfwPollEvents();
      } else {
        glfwWaitEventsTimeout(0.05);
      }
      if (!g_dropped.empty()) {
        viewer.open(g_dropped.front());
        g_dropped.clear();
      }
      if (const std::string t = windowTitle(viewer); t != title)
        glfwSetWindowTitle(window, (title = t).c_str());
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      viewer.frame();
      if (shot && frame == o.frames - 1) viewer.requestScreenshot(o.screenshot);
      const std::string written = viewer.render();
      glfwSwapBuffers(window);
      if (shot && frame == o.frames - 1) {
        if (written.empty()) {
          std::cerr << "error: " << viewer.state().message.text << "\n";
          status = 1;
        }
        break;
      }
    }
    ImGui_ImplGlfw_Shutdown();
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
