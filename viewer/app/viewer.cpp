// The viewer's frame: panels, canvas gestures, shortcuts, and rebuilding only the layers whose inputs
// changed (viewer.hpp).
#include "app/viewer.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <matmesh/io.hpp>
#include <matmesh/mat_io.hpp>
#include <matmesh/mesh_io.hpp>
#include <matmesh/offsets_svg.hpp>
#include <matmesh/pipeline.hpp>
#include <nlohmann/json.hpp>

#include "app/files.hpp"
#include "app/keys.hpp"
#include "panels/panels.hpp"
#include "render/image.hpp"
#include "scene/draft_layers.hpp"
#include "scene/grid.hpp"
#include "scene/mat_layers.hpp"
#include "scene/mesh_layers.hpp"
#include "scene/offset_layers.hpp"
#include "scene/region_layers.hpp"
#include "scene/shape_layers.hpp"
#include "scene/subdomain_layers.hpp"

namespace matmesh::viewer {

namespace fs = std::filesystem;

namespace {

// What an empty drawing shows: 100 × 100 units, so the automatic grid starts at a round spacing.
const Box kEmptyView = [] {
  Box b;
  b.add({0.0, 0.0});
  b.add({100.0, 100.0});
  return b;
}();

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Playback moves h by the largest radius in this many frames at speed 1: a frame's h depends on the
// frame count, never on the clock, so a picture at a given h is reproducible.
constexpr double kPlayFrames = 240.0;

bool isMedialAxisPick(const PickId& id) {
  return id.kind != PickId::Kind::None && id.kind != PickId::Kind::BoundaryElement;
}

// What a stage's run is called in its messages.
const char* runName(Stage s) {
  return s == Stage::Mesh ? "mesh" : s == Stage::Subdomains ? "subdomains" : "medial axis";
}

// A box about the triangle, three times its size, so it shows with its neighbours.
Box aroundTriangle(const std::array<Vec2, 3>& t) {
  Box b;
  for (Vec2 p : t) b.add(p);
  const Vec2 grow = b.max - b.min;
  b.add(b.min - grow);
  b.add(b.max + grow);
  return b;
}

}  // namespace

Viewer::Viewer(ViewerConfig config) : renderer_(std::make_unique<Renderer>()), worker_(config.wake) {
  s_.config = std::move(config);
  s_.stage = s_.config.stage;
  s_.offset_h = s_.config.offset;
  s_.show_panels = s_.config.panels;
  s_.recent = RecentFiles(s_.config.recent_file);
  s_.params = s_.config.params;
  s_.msh_version = s_.config.msh_version;
  if (!s_.config.assets_dir.empty()) s_.samples = listShapeFiles(s_.config.assets_dir);
  std::error_code ec;
  s_.browse_dir = fs::current_path(ec).string();
  s_.save_path = "drawing.json";
  s_.screenshot_path = "matmesh.png";
  s_.mat_svg_path = "medial-axis.svg";
  s_.mat_json_path = "medial-axis.json";
  s_.offsets_svg_path = "offsets.svg";
  s_.mesh_stem = "matmesh";
  pending_hidden_.insert(s_.config.hidden_layers.begin(), s_.config.hidden_layers.end());
}

void Viewer::post(Message::Level level, std::string text) { s_.message = {level, std::move(text)}; }

void Viewer::setDocument(Document doc) {
  doc.revision = next_doc_revision_++;
  // A drawing being edited keeps its last axis on show until the new one is ready; another shape
  // starts afresh.
  const bool edit = s_.mode == Mode::Draw && doc.path.empty() && !doc.regions.empty();
  s_.doc = std::move(doc);
  s_.hovered = s_.selected = canvas_hover_ = {};
  if (!edit && s_.mat) {
    s_.mat.reset();
    ++s_.mat_serial;
    s_.events.clear();
    s_.largest_radius = 0.0;
    s_.mat_error.clear();
    s_.offset_h = s_.config.offset;
    s_.playing = false;
  }
}

bool Viewer::open(const std::string& path) {
  const auto t0 = std::chrono::steady_clock::now();
  pipeline::Params params;
  params.until = pipeline::Stage::Prepare;
  pipeline::Result loaded = pipeline::run({path}, params);
  if (!loaded.ok()) {
    // "FILE: what, where", as `matmesh` prints it.
    s_.load_error = loaded.error->message;
    post(Message::Level::Error, s_.load_error);
    return false;
  }
  try {
    Document d;
    d.path = path;
    d.name = fs::path(path).filename().string();
    for (pipeline::Region& region : loaded.regions) d.regions.push_back(std::move(region.input));
    d.warnings = loaded.warnings;
    d.prepared = std::make_shared<const pipeline::Result>(std::move(loaded));
    const size_t count = d.regions.size();
    setMode(Mode::View);
    setDocument(std::move(d));
    s_.load_error.clear();
    s_.recent.add(path);
    const fs::path p(path);
    const fs::path json = p.extension() == ".json" ? p.parent_path() / (p.stem().string() + "-edited.json")
                                                   : p.parent_path() / (p.stem().string() + ".json");
    s_.save_path = json.string();
    s_.screenshot_path = p.stem().string() + ".png";
    s_.mat_svg_path = p.stem().string() + "-mat.svg";
    s_.mat_json_path = p.stem().string() + "-mat.json";
    s_.offsets_svg_path = p.stem().string() + "-offsets.svg";
    s_.mesh_stem = p.stem().string();
    char text[160];
    std::snprintf(text, sizeof text, "opened %zu region(s) in %.1f ms", count, msSince(t0));
    post(s_.doc.warnings.empty() ? Message::Level::Info : Message::Level::Warning,
         s_.doc.warnings.empty() ? text : std::string(text) + "; warning: " + s_.doc.warnings.front());
    fitView();
    return true;
  } catch (const std::exception& e) {
    // A filesystem error (the paths derived from the file's name).
    s_.load_error = e.what();
    post(Message::Level::Error, e.what());
    return false;
  }
}

void Viewer::show(std::vector<Shape> regions, std::string name) {
  Document d;
  d.name = std::move(name);
  d.regions = std::move(regions);
  setDocument(std::move(d));
  fitView();
}

bool Viewer::saveJson(const std::string& path) {
  if (s_.doc.regions.empty()) {
    post(Message::Level::Error, "nothing to save: there is no valid shape");
    return false;
  }
  try {
    io::writeJsonFile(path, s_.doc.regions);
  } catch (const io::Error& e) {
    post(Message::Level::Error, e.what());
    return false;
  }
  s_.recent.add(path);
  post(Message::Level::Info, "saved " + path);
  return true;
}

void Viewer::startDrawing(bool from_current_shape) {
  Draft d;
  if (from_current_shape) {
    std::vector<Shape> arcs;
    Tolerances tol;
    tol.curve = s_.params.prepare.tolerances.curve;
    std::vector<Issue> issues;
    for (const Shape& r : s_.doc.regions) arcs.push_back(pipeline::approximateValid(r, tol, issues));
    d = draftFromRegions(arcs);
  }
  s_.tool.reset(std::move(d));
  setMode(Mode::Draw);
  built_draft_ = 0;  // the document follows the new draft from the next frame
  if (!from_current_shape) fitView();
}

void Viewer::setMode(Mode mode) {
  if (mode == s_.mode) return;
  s_.mode = mode;
  s_.hovered = s_.selected = canvas_hover_ = {};
  s_.hovered_handle = {};
  // In draw mode the document is the draft's; leaving it keeps the last valid drawing on show. An
  // old file's error no longer applies to what is on screen.
  if (mode == Mode::Draw) {
    built_draft_ = 0;
    s_.load_error.clear();
  }
}

double Viewer::gridSpacing() const {
  return s_.grid_spacing > 0 ? s_.grid_spacing
                             : autoGridSpacing(s_.camera.scale(), 24.0 * s_.config.ui_scale);
}

void Viewer::setStage(Stage stage) {
  if (stage == s_.stage) return;
  s_.stage = stage;
  s_.playing = false;
  s_.hovered = s_.selected = canvas_hover_ = {};
}

void Viewer::stepEvent(bool forward) {
  s_.playing = false;
  s_.offset_h = adjacentEventH(s_.events, std::max(s_.offset_h, 0.0), forward, s_.largest_radius);
}

void Viewer::togglePlay() {
  if (s_.playing || s_.largest_radius <= 0) {
    s_.playing = false;
    return;
  }
  if (s_.offset_h >= s_.largest_radius) s_.offset_h = 0.0;
  s_.playing = true;
}

PipelineRequest Viewer::request(pipeline::Stage until) const {
  PipelineRequest r;
  r.revision = s_.doc.revision;
  r.name = s_.doc.name;
  r.regions = s_.doc.regions;
  r.prepared = s_.doc.prepared;
  r.params = s_.params;
  r.params.until = until;
  r.before_rules = s_.stage == Stage::Subdomains && s_.before_rules;
  return r;
}

void Viewer::requestPipeline() {
  const bool wanted = needsMedialAxis(s_.stage) && !s_.doc.regions.empty();
  if (wanted) {
    PipelineRequest r = request(pipelineUntil(s_.stage));
    const bool changed = !asked_params_ || firstChangedStage(*asked_params_, r.params) ||
                         asked_params_->until != r.params.until;
    if (s_.doc.revision != asked_revision_ || changed || r.before_rules != asked_before_) {
      asked_revision_ = r.revision;
      asked_params_ = r.params;
      asked_before_ = r.before_rules;
      worker_.submit(std::move(r));
    }
  }
  s_.mat_busy = worker_.busy();
}

void Viewer::takeResult() {
  std::optional<PipelineResult> r = worker_.take();
  if (!r || r->revision != s_.doc.revision) return;
  s_.mat = std::move(r);
  ++s_.mat_serial;
  s_.events = offsetEvents(s_.mat->domains());
  s_.largest_radius = largestRadius(s_.mat->domains());
  s_.mat_error = s_.mat->error;
  s_.largest_length_scale = largestLengthScale(s_.mat->domains());
  if (s_.offset_h < 0) s_.offset_h = s_.largest_radius / 3.0;
  s_.offset_h = std::min(s_.offset_h, s_.largest_radius);
  // Indices into the old results name nothing in the new ones.
  if (isMedialAxisPick(s_.hovered)) s_.hovered = canvas_hover_ = {};
  if (isMedialAxisPick(s_.selected)) s_.selected = {};
  size_t points = 0, branches = 0;
  for (const MatDomain& d : s_.mat->domains()) {
    points += d.axis.branch_points.size();
    branches += d.axis.branches.size();
  }
  size_t subdomains = 0, triangles = 0;
  for (const MatDomain& d : s_.mat->domains()) {
    subdomains += d.decomposition.subdomains.size();
    triangles += d.mesh.triangles.size();
  }
  char text[240];
  const int n = std::snprintf(text, sizeof text, "%s in %.1f ms: %zu branch points, %zu branches",
                              runName(s_.stage), s_.mat->ms, points, branches);
  const pipeline::Result& p = *s_.mat->pipeline;
  if (p.has(pipeline::Stage::Mesh))
    std::snprintf(text + n, sizeof text - size_t(n), ", %zu subdomains, %zu triangles", subdomains,
                  triangles);
  else if (p.has(pipeline::Stage::Decompose))
    std::snprintf(text + n, sizeof text - size_t(n), ", %zu subdomains", subdomains);
  else
    std::snprintf(text + n, sizeof text - size_t(n), ", %zu stages", s_.events.size());
  const std::string error = std::string(runName(s_.stage)) + ": " + s_.mat_error;
  post(s_.mat_error.empty() ? Message::Level::Info : Message::Level::Error,
       s_.mat_error.empty() ? text
       : s_.mat->kept       ? error + " (the last good result stays)"
                            : error);
}

void Viewer::advancePlayback() {
  if (!s_.playing) return;
  if (s_.stage != Stage::Offsets || s_.largest_radius <= 0) {
    s_.playing = false;
    return;
  }
  s_.offset_h = std::min(s_.largest_radius, s_.offset_h + s_.play_speed * s_.largest_radius / kPlayFrames);
  if (s_.offset_h >= s_.largest_radius) s_.playing = false;
}

bool Viewer::exportMedialAxis(const std::string& path) {
  if (!s_.mat || s_.mat->domains().empty() || !s_.mat->error.empty()) {
    post(Message::Level::Error, "nothing to export: there is no medial axis without errors");
    return false;
  }
  std::vector<MedialAxis> axes;
  for (const MatDomain& d : s_.mat->domains()) axes.push_back(d.axis);
  try {
    const std::string source = s_.doc.path.empty() ? s_.doc.name : s_.doc.path;
    io::writeFile(path,
                  fs::path(path).extension() == ".svg"
                      ? io::matToSvg(axes, source)
                      : io::matToJson(axes, source, s_.mat->params().mat.threshold_angle_deg).dump() + "\n");
  } catch (const std::exception& e) {
    post(Message::Level::Error, e.what());
    return false;
  }
  post(Message::Level::Info, "wrote " + path);
  return true;
}

bool Viewer::exportMesh(const std::string& path, bool coarse) {
  if (s_.doc.regions.empty()) {
    post(Message::Level::Error, "nothing to export: there is no valid shape");
    return false;
  }
  PipelineRequest r = request(pipeline::Stage::Mesh);
  r.params.output.coarse = coarse;
  const std::shared_ptr<const pipeline::Result> run =
      runPipeline(r, s_.mat ? s_.mat->pipeline.get() : nullptr);
  if (run->error) {
    post(Message::Level::Error, run->error->message);
    return false;
  }
  const io::MeshWriteOptions options{s_.msh_version, s_.doc.path.empty() ? s_.doc.name : s_.doc.path};
  try {
    if (coarse) {
      std::vector<CoarseMesh> meshes;
      for (const pipeline::Region& region : run->regions) meshes.push_back(region.coarse);
      io::writeCoarseMesh(path, meshes, options);
    } else {
      std::vector<Mesh> meshes;
      for (const pipeline::Region& region : run->regions) meshes.push_back(region.mesh);
      io::writeMesh(path, meshes, options);
    }
  } catch (const std::exception& e) {
    post(Message::Level::Error, e.what());
    return false;
  }
  post(Message::Level::Info, "wrote " + path);
  return true;
}

void Viewer::flyTo(const PickId& triangle) {
  const auto corners = findTriangle(s_.domains(), triangle);
  if (!corners) return;
  fly_from_ = {s_.camera.pixelToWorld({s_.canvas.min.x, s_.canvas.max.y}),
               s_.camera.pixelToWorld({s_.canvas.max.x, s_.canvas.min.y})};
  fly_to_ = aroundTriangle(*corners);
  fly_frame_ = 0;
  s_.selected = triangle;
}

void Viewer::advanceFlight() {
  if (fly_frame_ >= kFlyFrames) return;
  ++fly_frame_;
  // Smoothstep in frames, never in time: the same clicks give the same pictures.
  const double t = double(fly_frame_) / kFlyFrames, a = t * t * (3.0 - 2.0 * t);
  const Vec2 c0 = 0.5 * (fly_from_.min + fly_from_.max), c1 = 0.5 * (fly_to_.min + fly_to_.max);
  const Vec2 s0 = fly_from_.max - fly_from_.min, s1 = fly_to_.max - fly_to_.min;
  // The size changes geometrically, so the zoom looks steady across many orders of magnitude.
  const double k0 = std::max(s0.x, s0.y), k1 = std::max(s1.x, s1.y);
  const double k = k0 * std::pow(k1 / k0, a);
  const Vec2 c = c0 + (c1 - c0) * a;
  const Vec2 half = 0.5 * Vec2{k, k};
  Box view;
  view.add(c - half);
  view.add(c + half);
  s_.camera.fit(view, s_.canvas, 0.0);
}

bool Viewer::exportOffsets(const std::string& path) {
  if (!s_.mat || s_.mat->domains().empty() || s_.offset_h < 0) {
    post(Message::Level::Error, "nothing to export: there is no medial axis yet");
    return false;
  }
  try {
    io::writeFile(path, io::offsetsToSvg(s_.mat->domains(), s_.offset_h, s_.doc.name));
  } catch (const std::exception& e) {
    post(Message::Level::Error, e.what());
    return false;
  }
  post(Message::Level::Info, "wrote " + path);
  return true;
}

void Viewer::frame() {
  frame_start_ = std::chrono::steady_clock::now();
  s_.hovered_event = -1;  // the event list sets it while a row is under the pointer
  takeResult();           // first, so panels and shortcuts of this frame see the newest results
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 fb{io.DisplaySize.x * io.DisplayFramebufferScale.x,
                io.DisplaySize.y * io.DisplayFramebufferScale.y};
  s_.camera.setViewport(fb);
  s_.canvas = {{0.0, 0.0}, fb};
  // Panels draw before the canvas is picked, so they see last frame's canvas hover; a row hovered in
  // the inspector's list replaces it.
  s_.hovered = canvas_hover_;
  if (s_.show_panels) drawPanels();
  canvasInput();
  shortcuts();
  requestPipeline();  // after the panels and shortcuts that change the stage or the parameters
  advancePlayback();
  advanceFlight();
  updateScene();
}

void Viewer::drawPanels() {
  const ImGuiIO& io = ImGui::GetIO();
  const float top = menuBar(*this);
  const float bottom = statusBar(*this);
  const float width = 330.0f * s_.config.ui_scale / io.DisplayFramebufferScale.x;
  ImGui::SetNextWindowPos({0.0f, top});
  ImGui::SetNextWindowSize({width, io.DisplaySize.y - top - bottom});
  constexpr ImGuiWindowFlags side = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove |
                                    ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("##side", nullptr, side)) {
    filePanel(*this);
    stagePanel(*this);
    offsetsPanel(*this);
    tuningPanel(*this);
    subdomainsPanel(*this);
    meshPanel(*this);
    inspectorPanel(*this);
    layersPanel(*this);
    drawPanel(*this);
  }
  ImGui::End();
  const Vec2 fbs{io.DisplayFramebufferScale.x, io.DisplayFramebufferScale.y};
  s_.canvas = {Vec2{width, top} * fbs, Vec2{io.DisplaySize.x, io.DisplaySize.y - bottom} * fbs};
  messageBanner(*this);
  if (s_.show_help) helpPanel(*this);
}

void Viewer::canvasInput() {
  const ImGuiIO& io = ImGui::GetIO();
  const bool valid = ImGui::IsMousePosValid();
  const Vec2 px =
      valid ? Vec2{io.MousePos.x * io.DisplayFramebufferScale.x, io.MousePos.y * io.DisplayFramebufferScale.y}
            : Vec2{-1.0};
  const bool over = valid && !io.WantCaptureMouse;
  Camera& cam = s_.camera;
  const double radius = pickRadiusPx() / cam.scale();
  const bool draw = s_.mode == Mode::Draw;

  if (over && io.MouseWheel != 0.0f) cam.zoomAbout(px, std::pow(1.2, double(io.MouseWheel)));
  const Vec2 world = cam.pixelToWorld(px);
  s_.pointer = over || drag_button_ >= 0 ? std::optional<Vec2>(world) : std::nullopt;

  if (drag_button_ < 0 && over) {
    for (int b = 0; b < 3; ++b) {
      if (!ImGui::IsMouseClicked(b)) continue;
      drag_button_ = b;
      dragged_ = false;
      press_px_ = last_px_ = px;
      if (draw && b == 0) s_.tool.press(world, radius);
      break;
    }
  }
  if (drag_button_ >= 0) {
    if (distance(px, press_px_) > 3.0 * s_.config.ui_scale) dragged_ = true;
    const bool pans = drag_button_ != 0 || !draw;
    if (pans && dragged_ && valid) cam.panBy(px - last_px_);
    if (draw && drag_button_ == 0 && valid) s_.tool.drag(cam.pixelToWorld(px));
    if (valid) last_px_ = px;
    if (!ImGui::IsMouseDown(drag_button_)) {
      if (draw && drag_button_ == 0) s_.tool.release();
      if (!draw && drag_button_ == 0 && !dragged_) {
        const auto hit = s_.scene.pick(cam, px, pickRadiusPx());
        s_.selected = hit ? hit->id : PickId{};
      }
      if (draw && drag_button_ == 1 && !dragged_) s_.tool.removeAt(world, radius);
      drag_button_ = -1;
    }
  }
  canvas_hover_ = {};
  if (draw) {
    s_.hovered_handle = s_.tool.active() ? s_.tool.active()
                        : over           ? s_.tool.handleAt(world, radius)
                                         : Handle{};
  } else if (over && drag_button_ < 0) {
    if (const auto hit = s_.scene.pick(cam, px, pickRadiusPx())) canvas_hover_ = hit->id;
    s_.hovered = canvas_hover_;
  }
}

void Viewer::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;  // typing into a text field
  auto pressed = [](int k) { return ImGui::IsKeyPressed(k, false); };
  const bool ctrl = io.KeyCtrl, draw = s_.mode == Mode::Draw;
  if (ctrl) {
    if (pressed('Z')) io.KeyShift ? s_.tool.redo() : s_.tool.undo();
    if (pressed('Y')) s_.tool.redo();
    if (pressed('S')) saveJson(s_.save_path);
    if (pressed('O')) s_.show_panels = s_.focus_path_field = true;
    if (pressed('N')) startDrawing(false);
    if (pressed('Q')) s_.quit = true;
    return;
  }
  if (pressed('F')) fitView();
  if (pressed(key::kTab)) s_.show_panels = !s_.show_panels;
  if (pressed(key::kF1) || pressed('H')) s_.show_help = !s_.show_help;
  if (pressed('D')) setMode(draw ? Mode::View : Mode::Draw);
  if (pressed('E')) startDrawing(true);
  if (pressed('G')) s_.snap = !s_.snap;
  if (pressed('P')) requestScreenshot(s_.screenshot_path);
  for (Stage st : kAllStages)
    if (pressed('1' + int(st))) setStage(st);
  if (s_.stage == Stage::Offsets) {
    if (pressed(key::kSpace)) togglePlay();
    if (pressed(key::kLeft)) stepEvent(false);
    if (pressed(key::kRight)) stepEvent(true);
  }
  if (pressed(key::kEqual)) s_.camera.zoomAbout(s_.canvas.center(), 1.25);
  if (pressed(key::kMinus)) s_.camera.zoomAbout(s_.canvas.center(), 1.0 / 1.25);
  if (draw) {
    if (pressed(key::kEnter) || pressed(key::kKeypadEnter)) s_.tool.closeOpenLoop();
    if (pressed(key::kEscape)) s_.tool.dropOpenLoop();
    if ((pressed(key::kDelete) || pressed(key::kBackspace)) && s_.pointer)
      s_.tool.removeAt(*s_.pointer, pickRadiusPx() / s_.camera.scale());
  } else if (pressed(key::kEscape)) {
    s_.selected = {};
  }
}

void Viewer::fitNow() {
  Box box;
  for (const Shape& r : s_.doc.regions) box.add(r.boundingBox());
  if (s_.mode == Mode::Draw)
    for (const DraftLoop& l : s_.tool.draft().loops)
      for (Vec2 p : l.points) box.add(p);
  if (box.empty()) box = kEmptyView;
  s_.camera.fit(box, s_.canvas, 24.0 * s_.config.ui_scale);
}

void Viewer::updateScene() {
  Scene& sc = s_.scene;
  const bool draw = s_.mode == Mode::Draw;
  bool draft_changed = false;
  if (draw) {
    s_.tool.setSnap(s_.snap, gridSpacing());
    if (s_.tool.revision() != built_draft_) {
      s_.check = checkDraft(s_.tool.draft());
      Document d;
      d.name = "drawing";
      d.regions = s_.check.regions;  // nothing while invalid: no fill under red edges
      setDocument(std::move(d));
      built_draft_ = s_.tool.revision();
      draft_changed = true;
    }
  }
  if (fit_pending_) {
    fitNow();
    fit_pending_ = false;
  }
  const double scale = s_.camera.scale();
  const bool rescale = built_scale_ <= 0 || scale > 2.0 * built_scale_ || scale < 0.5 * built_scale_;
  const double tolerance = 0.25 / scale;  // a quarter pixel
  const bool shapes = rescale || s_.doc.revision != built_doc_;
  if (shapes) {
    buildShapeLayers(sc, s_.doc.regions, tolerance, s_.params.prepare.tolerances.curve);
    built_doc_ = s_.doc.revision;
    built_scale_ = scale;
  }
  const bool stage_rebuilt = updateStageLayers(rescale, tolerance);
  const bool picks = shapes || stage_rebuilt;
  if (picks || s_.hovered != built_hover_) buildHighlight(sc, layer::kHover, s_.hovered);
  if (picks || s_.selected != built_selection_) buildHighlight(sc, layer::kSelection, s_.selected);
  built_hover_ = s_.hovered;
  built_selection_ = s_.selected;

  if (draw) {
    const std::optional<Vec2> pointer =
        s_.pointer ? std::optional<Vec2>(s_.tool.snapped(*s_.pointer)) : std::nullopt;
    if (draft_changed || shapes || built_mode_ != Mode::Draw || pointer != built_pointer_ ||
        s_.hovered_handle != built_handle_)
      buildDraftLayers(sc, s_.tool.draft(), s_.check, s_.hovered_handle, pointer, tolerance);
    built_pointer_ = pointer;
    built_handle_ = s_.hovered_handle;
  } else if (built_mode_ == Mode::Draw) {
    clearDraftLayers(sc);
  }
  built_mode_ = s_.mode;

  const bool grid = s_.show_grid || (draw && s_.snap);
  const double spacing = gridSpacing();
  const Box view = s_.camera.visibleWorld();
  if (grid != built_grid_shown_ ||
      (grid && (!(view == built_grid_view_) || spacing != built_grid_spacing_))) {
    buildGrid(sc, s_.camera, spacing, grid);
    built_grid_shown_ = grid;
    built_grid_view_ = view;
    built_grid_spacing_ = spacing;
  }

  for (auto it = pending_hidden_.begin(); it != pending_hidden_.end();) {
    if (Layer* l = sc.find(*it)) {
      l->style.visible = false;
      it = pending_hidden_.erase(it);
    } else {
      ++it;
    }
  }
}

bool Viewer::updateStageLayers(bool rescaled, double tolerance) {
  Scene& sc = s_.scene;
  // New results or another stage rebuild everything; a new zoom only what is sampled at the display
  // tolerance (not the mesh, which is drawn exact).
  bool fresh = false;
  if (s_.stage != built_stage_) {
    for (const char* name : stageLayers(built_stage_)) sc.clear(name);
    built_stage_ = s_.stage;
    fresh = true;
  }
  if (s_.mat_serial != built_mat_) {
    built_mat_ = s_.mat_serial;
    fresh = true;
  }
  bool rebuild = fresh || rescaled;
  const std::vector<MatDomain>& domains = s_.domains();
  switch (s_.stage) {
    case Stage::Shape:
      return false;
    case Stage::Offsets: {
      if (rebuild || s_.offset_h != built_h_) {
        s_.contours = buildOffsetLayers(sc, domains, s_.offset_h, tolerance);
        built_h_ = s_.offset_h;
      }
      const bool valid = s_.hovered_event >= 0 && s_.hovered_event < int(s_.events.size());
      if (rebuild || s_.hovered_event != built_event_)
        buildEventLayer(sc, domains, valid ? &s_.events[size_t(s_.hovered_event)] : nullptr, tolerance);
      built_event_ = s_.hovered_event;
      break;
    }
    case Stage::Mat:
      if (rebuild) buildMatLayers(sc, domains, tolerance);
      if (rebuild || s_.hovered != built_disc_id_ || s_.pointer != built_disc_pointer_) {
        // A branch point's disc needs no pointer (hovered in the inspector's list too).
        const Vec2 at = s_.pointer ? *s_.pointer : Vec2{0.0};
        const bool point = s_.hovered.kind == PickId::Kind::BranchPoint;
        buildDiscLayer(sc, s_.pointer || point ? discAt(domains, s_.hovered, at, tolerance) : std::nullopt,
                       tolerance);
        built_disc_id_ = s_.hovered;
        built_disc_pointer_ = s_.pointer;
      }
      break;
    case Stage::Regions:
      if (rebuild) buildRegionLayers(sc, domains, tolerance);
      break;
    case Stage::Subdomains:
      rebuild = rebuild || s_.before_rules != built_before_ || s_.subdomain_coloring != built_coloring_;
      if (rebuild) buildSubdomainLayers(sc, s_.subdomainDomains(), s_.subdomain_coloring, tolerance);
      built_before_ = s_.before_rules;
      built_coloring_ = s_.subdomain_coloring;
      break;
    case Stage::Mesh:
      rebuild = fresh || s_.quality != built_quality_;
      // The refinement outlines are sampled at the display tolerance, but redrawn only with the mesh.
      if (rebuild)
        s_.mesh_summary =
            buildMeshLayers(sc, domains, s_.quality,
                            s_.mat ? s_.mat->params().mesh.refine : s_.params.mesh.refine, tolerance);
      built_quality_ = s_.quality;
      if (Layer* edges = sc.find(layer::kMeshEdges))
        edges->fade = meshEdgeFade(s_.mesh_summary, s_.camera.scale());
      break;
  }
  return rebuild;
}

std::string Viewer::render() {
  renderer_->draw(s_.scene, s_.camera, palette::kBackground, s_.config.ui_scale);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  const double ms = msSince(frame_start_);
  s_.frame_ms = s_.frame_ms == 0.0 ? ms : 0.9 * s_.frame_ms + 0.1 * ms;
  if (!screenshot_request_) return "";
  const std::string path = *screenshot_request_;
  screenshot_request_.reset();
  try {
    const Vec2 fb = s_.camera.viewport();
    writePng(readFramebuffer(int(fb.x), int(fb.y)), path);
    post(Message::Level::Info, "wrote " + path);
    return path;
  } catch (const std::exception& e) {
    post(Message::Level::Error, e.what());
    return "";
  }
}

}  // namespace matmesh::viewer
