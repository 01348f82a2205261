// The viewer application without its platform: state, commands, canvas interaction and the panels of
// one frame, and drawing that frame. Input comes through ImGui's io (the GLFW backend fills it in the
// window, the headless driver sets it by hand), so the window and the headless binary run exactly the
// same frames and their pictures agree.
//
// Frame protocol: platform NewFrame → ImGui::NewFrame → Viewer::frame → Viewer::render → swap.
//
// The viewer reads core results and never computes geometry: shapes come from io::load or from the
// draw mode's draft through the core's validator; what is drawn is built by the scene/ builders.
#pragma once

#include <chrono>
#include <matmesh/shape.hpp>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/recent_files.hpp"
#include "render/renderer.hpp"
#include "scene/camera.hpp"
#include "scene/draw_tool.hpp"
#include "scene/scene.hpp"

namespace matmesh::viewer {

struct ViewerConfig {
  bool panels = true;                      // menus, side panel and status bar (off: the canvas alone)
  std::vector<std::string> hidden_layers;  // layers hidden from the start
  float ui_scale = 1.0f;                   // logical to framebuffer pixels (HiDPI content scale)
  std::string recent_file;                 // where recent files are kept ("" in memory only)
  std::string assets_dir;                  // samples for the Samples menu ("" none)
};

enum class Mode { View, Draw };

/// What is shown: the regions of a file or of the draw mode.
struct Document {
  std::string path;  // the file it came from, "" for a drawing
  std::string name;  // for the title and the status bar
  std::vector<Shape> regions;
  std::vector<std::string> warnings;  // the reader's (dropped zero-length elements, …)
  std::uint64_t revision = 0;         // changes with the regions (the shape layers' dirty flag)
};

/// A line for the status bar, by channel (Polyscope's info / warning / error).
struct Message {
  enum class Level { Info, Warning, Error };
  Level level = Level::Info;
  std::string text;
};

/// Everything panels read and change. Fields are plain so each panel stays a small function of it.
struct ViewerState {
  ViewerConfig config;
  Document doc;
  std::string load_error;  // the reader's error for the last file that failed, shown until dismissed
  Scene scene;
  Camera camera;
  PixelRect canvas;  // the part of the framebuffer the panels leave free, pixels
  Mode mode = Mode::View;
  PickId hovered, selected;
  std::optional<Vec2> pointer;  // world point under the mouse when it is over the canvas

  DrawTool tool;
  DraftCheck check;
  Handle hovered_handle;
  bool snap = true;           // snap drawn vertices to the grid (G)
  double grid_spacing = 0.0;  // world units; 0 follows the zoom (autoGridSpacing)
  bool show_grid = false;     // also outside draw mode

  double curve_tolerance = 0.0;  // relative to the diagonal; set from approximate.hpp's default

  RecentFiles recent;
  std::vector<std::string> samples;
  std::string browse_dir;  // the file panel's folder
  std::string listed_dir;  // the folder the listing below was read from (refreshed on change)
  std::vector<std::string> listed_folders, listed_files;
  std::string path_field;         // the file panel's path text field
  std::string save_path;          // where Save as JSON writes
  std::string screenshot_path;    // where Export PNG writes
  bool focus_path_field = false;  // Ctrl+O: the file panel takes the keyboard next frame

  bool show_panels = true;
  bool show_help = false;
  bool quit = false;

  Message message;
  double frame_ms = 0.0;  // smoothed time to build and draw a frame (CPU side), not the idle time between
};

class Viewer {
 public:
  /// Needs a current GL 3.3 core context and a UiContext.
  explicit Viewer(ViewerConfig config);

  ViewerState& state() { return s_; }
  const ViewerState& state() const { return s_; }

  // Commands (menus, panels, shortcuts, the platform).
  /// Loads a shape file with io::load. On failure the current shape stays and the reader's error is
  /// shown in the window; returns whether it loaded.
  bool open(const std::string& path);
  /// Shows regions that come from code rather than a file (tests, the draw mode).
  void show(std::vector<Shape> regions, std::string name);
  /// Writes the current regions in the project's JSON format; reports in the status bar.
  bool saveJson(const std::string& path);
  /// Writes the next rendered frame to a PNG file.
  void requestScreenshot(const std::string& path) { screenshot_request_ = path; }
  /// Fits the regions (and in draw mode the draft) into the canvas, next frame, when the canvas size
  /// is known.
  void fitView() { fit_pending_ = true; }
  /// Draw mode on a new drawing, or on the current shape (curves approximated to arcs first).
  void startDrawing(bool from_current_shape);
  void setMode(Mode mode);
  void post(Message::Level level, std::string text);

  /// Names given in config.hidden_layers that matched no layer so far.
  const std::set<std::string>& pendingHiddenLayers() const { return pending_hidden_; }

  /// UI and interaction for one frame; between ImGui::NewFrame and render().
  void frame();
  /// Draws the scene and the UI into the current framebuffer (ImGui::Render included) and writes a
  /// requested screenshot; returns the path written, or "".
  std::string render();

 private:
  void setDocument(Document doc);
  void drawPanels();
  void canvasInput();
  void shortcuts();
  void updateScene();
  void fitNow();
  double pickRadiusPx() const { return 6.0 * s_.config.ui_scale; }
  double gridSpacing() const;

  ViewerState s_;
  std::unique_ptr<Renderer> renderer_;
  std::set<std::string> pending_hidden_;
  std::optional<std::string> screenshot_request_;
  bool fit_pending_ = true;
  // What the scene was last built from (dirty flags).
  std::uint64_t next_doc_revision_ = 1;
  std::uint64_t built_doc_ = 0;
  double built_scale_ = 0.0;
  PickId built_hover_, built_selection_;
  std::uint64_t built_draft_ = 0;
  Handle built_handle_;
  std::optional<Vec2> built_pointer_;
  Box built_grid_view_;
  double built_grid_spacing_ = 0.0;
  bool built_grid_shown_ = false;
  Mode built_mode_ = Mode::View;
  PickId canvas_hover_;  // what the pointer was over on the canvas last frame
  // Pointer gestures on the canvas.
  int drag_button_ = -1;  // button pressed on the canvas, -1 none
  bool dragged_ = false;  // moved beyond the click threshold since the press
  Vec2 press_px_{0.0}, last_px_{0.0};
  std::chrono::steady_clock::time_point frame_start_;
};

}  // namespace matmesh::viewer
