// The viewer application without its platform: state, commands, canvas interaction and the panels of
// one frame, and drawing that frame. Input comes through ImGui's io (the GLFW backend fills it in the
// window, the headless driver sets it by hand), so the window and the headless binary run exactly the
// same frames and their pictures agree.
//
// Frame protocol: platform NewFrame → ImGui::NewFrame → Viewer::frame → Viewer::render → swap.
//
// The viewer reads core results and never computes geometry: shapes come from the pipeline's preparation
// stage (pipeline.hpp) or from the draw mode's draft through the core's validator; what is drawn is built
// by the scene/ builders.
#pragma once

#include <chrono>
#include <functional>
#include <matmesh/mesh_io.hpp>
#include <matmesh/shape.hpp>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/pipeline_worker.hpp"
#include "app/recent_files.hpp"
#include "render/renderer.hpp"
#include "scene/camera.hpp"
#include "scene/draw_tool.hpp"
#include "scene/mesh_layers.hpp"
#include "scene/scene.hpp"
#include "scene/stage.hpp"
#include "scene/subdomain_layers.hpp"

namespace matmesh::viewer {

struct ViewerConfig {
  bool panels = true;                      // menus, side panel and status bar (off: the canvas alone)
  std::vector<std::string> hidden_layers;  // layers hidden from the start
  float ui_scale = 1.0f;                   // logical to framebuffer pixels (HiDPI content scale)
  std::string recent_file;                 // where recent files are kept ("" in memory only)
  std::string assets_dir;                  // samples for the Samples menu ("" none)
  Stage stage = Stage::Shape;              // the stage shown first
  double offset = -1.0;                    // the first offset distance h; < 0: a third of the largest radius
  pipeline::Params params;                 // the first parameters of the pipeline (`until` is the stage's)
  std::string msh_version = io::MeshWriteOptions{}.msh_version;  // of exported .msh files
  std::function<void()> wake;  // called from the worker thread when a result is ready
};

enum class Mode { View, Draw };

/// What is shown: the regions of a file or of the draw mode.
struct Document {
  std::string path;  // the file it came from, "" for a drawing
  std::string name;  // for the title and the status bar
  std::vector<Shape> regions;
  std::vector<std::string> warnings;  // the reader's (dropped elements shorter than the join tolerance, …)
  std::uint64_t revision = 0;         // changes with the regions (the shape layers' dirty flag)
  /// A file's preparation stage as `open` ran it (null for a drawing): the worker goes on from it, as
  /// `matmesh mesh` goes on from its own, so an export is the command line's file.
  std::shared_ptr<const pipeline::Result> prepared;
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

  /// The pipeline's parameters as tuned (curve tolerance, threshold angle, the decomposition's rules, the
  /// mesh's size); `until` is set from the stage shown for each run.
  pipeline::Params params;
  std::string msh_version;  // of exported .msh files ("4.1" or "2.2")

  // The stages after the shape. The pipeline runs on the worker thread up to what the stage shows; until
  // a newer result arrives the last one stays on show, and a run that fails keeps the last good one.
  Stage stage = Stage::Shape;
  std::optional<PipelineResult> mat;  // the pipeline's results on show (the medial axis and later)
  std::uint64_t mat_serial = 0;       // changes with `mat` (the stage layers' dirty flag)
  bool mat_busy = false;              // a computation waits or runs
  std::string mat_error;              // the newest run's error (its results may be older), until dismissed
  std::vector<OffsetEvent> events;    // the offset stages of all domains, by h
  double largest_radius = 0.0;
  double offset_h = -1.0;   // the offset distance; < 0 until an axis arrives
  bool playing = false;     // h advances every frame
  float play_speed = 1.0f;  // the largest radius in 240 frames at speed 1
  int contours = 0;         // offset contours at offset_h
  int hovered_event = -1;   // index into events under the pointer in the event list
  std::string mat_svg_path, mat_json_path, offsets_svg_path;  // where the exports write
  std::string mesh_stem;  // the mesh exports write STEM-mesh.EXT and STEM-coarse.EXT

  // The subdomains stage: the decomposition before the processing rules instead of after, and the fill.
  bool before_rules = false;
  SubdomainColoring subdomain_coloring = SubdomainColoring::Sides;
  double largest_length_scale = 0.0;
  // The mesh stage: the measure the triangles are coloured by and its summary over the mesh on show.
  QualityMeasure quality = QualityMeasure::RadiusRatio;
  MeshSummary mesh_summary;

  /// The domains of the axis on show, none without one.
  const std::vector<MatDomain>& domains() const {
    static const std::vector<MatDomain> none;
    return mat ? mat->domains() : none;
  }
  /// The domains whose subdomains are on show: before the rules when asked and computed, else domains().
  const std::vector<MatDomain>& subdomainDomains() const {
    return before_rules && mat && mat->before ? mat->before->regions : domains();
  }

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
  /// Loads a shape file through the pipeline's preparation stage. On failure the current shape stays and
  /// its error is shown in the window; returns whether it loaded.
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
  void setStage(Stage stage);
  /// The threshold angle TA in degrees (the Stage panel's slider): the next frame asks the worker for
  /// the axis at it; the axis on show stays until that one arrives and replaces it.
  void setThresholdAngle(double degrees) { s_.params.mat.threshold_angle_deg = degrees; }
  /// Every parameter at once (the tuning sliders); the next frame reruns from the first stage changed.
  void setParams(const pipeline::Params& params) { s_.params = params; }
  /// Moves h to the previous or next offset stage's distance.
  void stepEvent(bool forward);
  /// Plays the grass-fire from h (from 0 when h is at the end), or pauses it.
  void togglePlay();
  /// The medial axis as `matmesh mat` writes it (io::matToSvg / io::matToJson), by the extension.
  bool exportMedialAxis(const std::string& path);
  /// The shape and its offset contours at the current h as an SVG picture.
  bool exportOffsets(const std::string& path);
  /// The fine mesh (or the coarse one) of every region with the parameters as tuned, in the format of the
  /// path's extension, as `matmesh mesh INPUT -o PATH` with the same options writes it (the same run
  /// from the same preparation, the same writer and options). Computes what the result on show lacks.
  bool exportMesh(const std::string& path, bool coarse);
  /// Moves the view over a few frames to show the triangle (the worst triangles list).
  void flyTo(const PickId& triangle);
  /// Blocks until the pipeline worker is idle (headless frames wait so pictures are reproducible).
  void waitForPipeline() { worker_.wait(); }
  /// Frames should come without waiting for input: playing, a result on its way, or a flight.
  bool animating() const { return s_.playing || s_.mat_busy || fly_frame_ < kFlyFrames; }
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
  /// Rebuilds the current stage's layers when their inputs changed; true when they were rebuilt.
  bool updateStageLayers(bool rescaled, double tolerance);
  /// Shows a finished result of the current document.
  void takeResult();
  /// Asks the worker for a run when the stage needs one and the document or a parameter changed.
  void requestPipeline();
  /// The request for a run up to `until` with the parameters as tuned.
  PipelineRequest request(pipeline::Stage until) const;
  /// The view's next step towards a triangle flown to.
  void advanceFlight();
  /// Playback: h moves one step per frame.
  void advancePlayback();
  void fitNow();
  double pickRadiusPx() const { return 6.0 * s_.config.ui_scale; }
  double gridSpacing() const;

  ViewerState s_;
  std::unique_ptr<Renderer> renderer_;
  PipelineWorker worker_;
  // What the worker was last asked for.
  std::uint64_t asked_revision_ = 0;
  std::optional<pipeline::Params> asked_params_;
  bool asked_before_ = false;
  // A flight to a triangle: from the box on show to the target's, over kFlyFrames frames.
  static constexpr int kFlyFrames = 12;
  int fly_frame_ = kFlyFrames;
  Box fly_from_, fly_to_;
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
  Stage built_stage_ = Stage::Shape;
  std::uint64_t built_mat_ = 0;
  bool built_before_ = false;
  SubdomainColoring built_coloring_ = SubdomainColoring::Sides;
  QualityMeasure built_quality_ = QualityMeasure::RadiusRatio;
  double built_h_ = -1.0;
  int built_event_ = -1;
  PickId built_disc_id_;
  std::optional<Vec2> built_disc_pointer_;
  PickId canvas_hover_;  // what the pointer was over on the canvas last frame
  // Pointer gestures on the canvas.
  int drag_button_ = -1;  // button pressed on the canvas, -1 none
  bool dragged_ = false;  // moved beyond the click threshold since the press
  Vec2 press_px_{0.0}, last_px_{0.0};
  std::chrono::steady_clock::time_point frame_start_;
};

}  // namespace matmesh::viewer
