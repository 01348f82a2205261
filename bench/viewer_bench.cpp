// matmesh-bench-viewer: the viewer's speed on the OSMesa software rasteriser (llvmpipe), with no X
// server (issues 4 and 21): frames per second of every stage of the largest shipped sample, of the mesh
// stage with about 200,000 triangles (the sample with a small --max-size), and the latency from a new
// threshold angle to the picture of the new medial axis, and from a new size factor (the Tuning slider)
// to the picture of the new mesh, on the largest glyph.
//
// Everything runs through the viewer's own code (headless/session.hpp): a frame is what the window
// draws — ImGui's new frame, Viewer::frame (panels, picking, rebuilding the layers whose inputs
// changed) and Viewer::render (scene and panels) — ended by glFinish, which the window's buffer swap
// waits for. The read-back of a headless screenshot is not part of a frame (the window never pays it);
// it is timed apart. Rasterising is single-threaded (LP_NUM_THREADS=0 unless the environment sets it).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <matmesh/pipeline.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/files.hpp"
#include "headless/session.hpp"
#include "render/gl.hpp"

using namespace matmesh;
using namespace matmesh::viewer;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// CPU time of the calling thread: with the rasteriser in this thread (LP_NUM_THREADS=0) it is the
// frame's own work, which other processes on a shared machine inflate less than wall time (they still
// share the caches and the cores' other hyperthread).
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

double loadAverage() {
  double load[1] = {0.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

std::string fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// What the medial axis sees of a file: its boundary elements after the pipeline's preparation (as the
// viewer's worker prepares them).
size_t approximatedElements(const std::string& path) {
  pipeline::Params params;
  params.until = pipeline::Stage::Prepare;
  const pipeline::Result prepared = pipeline::run({path}, params);
  if (!prepared.ok()) throw std::runtime_error(prepared.error->message);
  size_t n = 0;
  for (const pipeline::Region& region : prepared.regions) {
    const Shape& s = region.shape;
    n += s.outer.elements.size();
    for (const Loop& h : s.holes) n += h.elements.size();
  }
  return n;
}

struct Candidate {
  std::string path;
  size_t elements = 0;
};

std::string name(const std::string& path) { return fs::path(path).filename().string(); }

// `chosen` when given, else the file with the most elements among `paths`; with why, for the report.
std::string pick(std::string& chosen, const std::vector<std::string>& paths, const char* what) {
  if (!chosen.empty()) return "given on the command line";
  Candidate best;
  std::string counts;
  for (const std::string& p : paths) {
    const Candidate c{p, approximatedElements(p)};
    counts += (counts.empty() ? "" : ", ") + name(p) + " " + std::to_string(c.elements);
    if (c.elements > best.elements) best = c;
  }
  if (best.path.empty()) throw std::runtime_error(std::string("no ") + what + " to benchmark");
  chosen = best.path;
  return std::string("the largest ") + what + " by boundary elements after curve approximation (" + counts +
         ")";
}

struct Settings {
  int width = 1280, height = 800;
  int frames = 120;  // per run
  int runs = 7;
  int changes = 12;  // threshold angle changes
  std::string sample, glyph;
  std::vector<std::string> stages{"shape", "offsets", "mat", "regions", "subdomains", "mesh"};
  double large_max_size = 0.025;  // --max-size of the large mesh (about 200,000 triangles on plate.json)
};

ShotOptions sessionOptions(const Settings& st, const std::string& input, Stage stage) {
  ShotOptions o;
  o.input = input;
  o.width = st.width;
  o.height = st.height;
  o.stage = stage;
  o.assets_dir = MATMESH_ASSETS_DIR;  // the Samples menu lists them, as in the window
  return o;
}

// Frames until the stage shows its medial axis, shaders compiled and the layout settled; a stage that
// draws nothing would time an empty picture.
void warmUp(HeadlessSession& session) {
  for (int i = 0; i < 5; ++i) {
    session.viewer().waitForPipeline();
    session.frame();
  }
  const ViewerState& s = session.state();
  if (!s.mat_error.empty()) throw std::runtime_error(std::string(stageName(s.stage)) + ": " + s.mat_error);
  const std::vector<const char*> layers = stageLayers(s.stage);
  if (!layers.empty() && std::none_of(layers.begin(), layers.end(), [&](const char* name) {
        const Layer* l = s.scene.find(name);
        return l && !l->empty();
      }))
    throw std::runtime_error(std::string("the ") + stageName(s.stage) + " stage draws nothing");
}

struct FrameRow {
  std::string stage, scenario;
  std::vector<double> run_ms, cpu_ms;  // mean ms/frame of each run, wall and this thread's CPU time
};

// A pointer crossing the shape's bounding box corner to corner over a run: each frame picks, hovers
// whatever is there and, in the mat stage, moves the maximal disc.
Vec2 sweep(const ViewerState& s, int i, int n) {
  Box box;
  for (const Shape& r : s.doc.regions) box.add(r.boundingBox());
  const double t = n > 1 ? double(i) / (n - 1) : 0.5;
  return s.camera.worldToPixel(box.min + t * (box.max - box.min));
}

FrameRow timeFrames(HeadlessSession& session, const Settings& st, const char* stage, const char* scenario,
                    bool pointer, bool play, bool pan = false, bool zoom = false) {
  FrameRow row{stage, scenario, {}, {}};
  ViewerState& s = session.viewer().state();
  for (int run = 0; run < st.runs; ++run) {
    if (play) {  // the whole grass-fire in one run, from h = 0
      s.playing = false;
      s.offset_h = 0.0;
      s.play_speed = float(240.0 / st.frames);
      session.viewer().togglePlay();
    }
    const auto t0 = Clock::now();
    const double c0 = threadCpuMs();
    for (int i = 0; i < st.frames; ++i) {
      FrameInput in;
      if (pointer) in.mouse = sweep(s, i, st.frames);
      if (pan) s.camera.panBy({i % 2 ? -1.0 : 1.0, 0.0});  // a new view every frame, back and forth
      if (zoom) s.camera.zoomAbout(s.canvas.center(), i % 2 ? 1.0 / 1.01 : 1.01);
      session.frame(in);
    }
    row.run_ms.push_back(msSince(t0) / st.frames);
    row.cpu_ms.push_back((threadCpuMs() - c0) / st.frames);
  }
  return row;
}

struct LatencyRow {
  std::string stage;
  std::vector<double> total_ms, compute_ms, last_frame_ms;
  int frames = 0;  // frames drawn while waiting, over all changes
};

// From a parameter's change (what a slider calls) to the end of the frame that draws its result; frames
// run back to back meanwhile, as the window's loop does while a result is on its way. `param` names the
// parameter in the tuned and in the shown parameters, `values` what it takes in turn.
LatencyRow timeChanges(HeadlessSession& session, const Settings& st, const std::string& label,
                       double& (*param)(pipeline::Params&), const std::vector<double>& values) {
  LatencyRow row{label, {}, {}, {}, 0};
  ViewerState& s = session.viewer().state();
  for (int c = 0; c < st.changes; ++c) {
    double v = values[size_t(c) % values.size()];
    if (v == param(s.params)) v *= 1.01;
    pipeline::Params p = s.params;
    param(p) = v;
    const auto t0 = Clock::now();
    session.viewer().setParams(p);
    auto frame_start = t0;
    auto shown = [&] {
      pipeline::Params q = s.mat->params();
      return param(q);
    };
    do {
      frame_start = Clock::now();
      session.frame();
      ++row.frames;
      if (msSince(t0) > 60000.0) throw std::runtime_error("no result after 60 s");
    } while (!s.mat || shown() != v);
    row.total_ms.push_back(msSince(t0));
    row.compute_ms.push_back(s.mat->ms);
    row.last_frame_ms.push_back(msSince(frame_start));
    if (!s.mat_error.empty()) throw std::runtime_error(label + ": " + s.mat_error);
    for (int i = 0; i < 3; ++i) session.frame();  // settle, untimed
  }
  return row;
}

double& thresholdAngle(pipeline::Params& p) { return p.mat.threshold_angle_deg; }
double& sizeFactor(pipeline::Params& p) { return p.mesh.size; }

std::string report(const Settings& st, const std::string& why_sample, const std::string& why_glyph,
                   const std::vector<FrameRow>& frames, double readback_ms,
                   const std::vector<LatencyRow>& latency, const std::string& large,
                   const std::string& machine) {
  std::ostringstream out;
  out << "## Frames per second, " << name(st.sample) << "\n\n"
      << "| stage | pointer | ms/frame (median) | fps | runs: min – max ms/frame | CPU ms/frame |\n"
      << "| --- | --- | ---: | ---: | ---: | ---: |\n";
  for (const FrameRow& r : frames) {
    const double m = median(r.run_ms);
    const auto [lo, hi] = std::minmax_element(r.run_ms.begin(), r.run_ms.end());
    out << "| " << r.stage << " | " << r.scenario << " | " << fmt("%.2f", m) << " | "
        << fmt("%.1f", 1000.0 / m) << " | " << fmt("%.2f", *lo) << " – " << fmt("%.2f", *hi) << " | "
        << fmt("%.2f", median(r.cpu_ms)) << " |\n";
  }
  std::ostringstream head;
  head << "- sample: `" << name(st.sample) << "`, " << why_sample << "\n"
       << "- " << st.width << "×" << st.height << ", panels on; " << st.runs << " runs of " << st.frames
       << " frames per row, the median run's mean; a frame = ImGui new frame + Viewer::frame + "
       << "Viewer::render + glFinish (no read-back; a read-back adds " << fmt("%.2f", readback_ms)
       << " ms, headless screenshots only); CPU ms/frame: the median run's CPU time of the drawing "
       << "thread, "
       << (std::string(std::getenv("LP_NUM_THREADS")) == "0"
               ? "which does all the rasterising, so other load on the machine changes it less than wall "
                 "time\n"
               : "without the rasteriser's own threads (LP_NUM_THREADS is not 0)\n")
       << "- pointer: `none` nothing moves (only drawing); `sweep` the pointer crosses the shape, a new "
       << "position every frame (picking, hover highlight, the mat stage's maximal disc); `playing` the "
       << "offsets playback, the contours rebuilt every frame (the grass-fire from 0 to the largest "
       << "radius in one run); `pan` the view moves a whole pixel every frame (a drag), which shifts the "
       << "mesh's cached picture; `zoom` the scale changes by 1 % every frame (the wheel), which draws the "
       << "mesh again every frame\n"
       << machine << "- `mesh (large)`: " << large << "\n"
       << "- issue 4's targets: at least 30 fps in the mat and regions stages; under 100 ms from a new "
       << "threshold angle to its picture; issue 21's: at least 30 fps with 200,000 triangles, under 100 ms "
       << "from a slider change to the new mesh of a glyph\n";
  std::ostringstream lat;
  lat << "## Slider to picture, " << name(st.glyph) << "\n\nLatency on `" << name(st.glyph) << "`, "
      << why_glyph
      << ": from the slider's call (a new threshold angle TA, or a new size factor F) to the end "
      << "of the frame that draws the result, over " << st.changes << " changes each; `compute` is the "
      << "worker's (the pipeline rerun from the stage the parameter belongs to: the medial axis for TA, the "
      << "mesh for F; on its own thread while frames go on), `last frame` the frame that takes the result, "
      << "rebuilds the stage's layers and draws them.\n\n"
      << "| stage, parameter | latency median ms | max ms | compute median ms | last frame median ms | "
         "frames "
         "per change |\n"
      << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const LatencyRow& r : latency)
    lat << "| " << r.stage << " | " << fmt("%.1f", median(r.total_ms)) << " | "
        << fmt("%.1f", *std::max_element(r.total_ms.begin(), r.total_ms.end())) << " | "
        << fmt("%.1f", median(r.compute_ms)) << " | " << fmt("%.1f", median(r.last_frame_ms)) << " | "
        << fmt("%.1f", double(r.frames) / r.total_ms.size()) << " |\n";
  return head.str() + (frames.empty() ? "" : "\n" + out.str()) + (latency.empty() ? "" : "\n" + lat.str());
}

std::string firstLine(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return line.substr(line.find(':') + 2);
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  Settings st;
  std::string out_dir = MATMESH_BENCH_RESULTS_DIR;
  bool no_write = false;
  CLI::App cli{"matmesh-bench-viewer: headless frame rates per stage and threshold-angle latency"};
  cli.add_option("--frames", st.frames, "frames per run")->check(CLI::PositiveNumber);
  cli.add_option("--runs", st.runs, "runs per stage (the median is reported)")->check(CLI::PositiveNumber);
  cli.add_option("--changes", st.changes, "threshold angle changes")->check(CLI::PositiveNumber);
  cli.add_option("--sample", st.sample, "shape for the frame rates (default: the largest in assets/)");
  cli.add_option("--glyph", st.glyph, "shape for the latency (default: the largest tests/data/svg/glyph_*)");
  cli.add_option("--stages", st.stages, "stages to time (latency: mat, regions and mesh only)")
      ->delimiter(',')
      ->check(CLI::IsMember({"shape", "offsets", "mat", "regions", "subdomains", "mesh"}));
  cli.add_option("--large-max-size", st.large_max_size, "--max-size of the large mesh stage row (0: no row)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cli.add_option("--out", out_dir, "where viewer.md is written");
  cli.add_flag("--no-write", no_write, "print only");
  CLI11_PARSE(cli, argc, argv);

  setenv("LP_NUM_THREADS", "0", 0);  // single-threaded rasteriser, unless asked otherwise
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  try {
    std::vector<std::string> glyph_files;
    for (const std::string& f : listShapeFiles(MATMESH_GLYPH_DIR))
      if (name(f).rfind("glyph_", 0) == 0) glyph_files.push_back(f);
    const std::string why_sample = pick(st.sample, listShapeFiles(MATMESH_ASSETS_DIR), "shipped sample");
    const std::string why_glyph = pick(st.glyph, glyph_files, "glyph");
    const double load_start = loadAverage();
    const auto t0 = Clock::now();

    std::vector<FrameRow> frames;
    double readback_ms = 0.0;
    std::string renderer;
    auto chosen = [&](Stage s) {
      return std::find(st.stages.begin(), st.stages.end(), stageName(s)) != st.stages.end();
    };
    for (Stage stage : kAllStages) {
      if (!chosen(stage)) continue;
      HeadlessSession session(sessionOptions(st, st.sample, stage));
      warmUp(session);
      if (renderer.empty()) {
        renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        const auto r0 = Clock::now();
        for (int i = 0; i < 10; ++i) session.capture();
        readback_ms = msSince(r0) / 10;
      }
      frames.push_back(timeFrames(session, st, stageName(stage), "none", false, false));
      frames.push_back(timeFrames(session, st, stageName(stage), "sweep", true, false));
      if (stage == Stage::Offsets)
        frames.push_back(timeFrames(session, st, "offsets", "playing", false, true));
      std::cerr << stageName(stage) << " done\n";
    }
    std::string large = "not run";
    if (chosen(Stage::Mesh) && st.large_max_size > 0) {
      ShotOptions o = sessionOptions(st, st.sample, Stage::Mesh);
      o.params.mesh.max_size = st.large_max_size;
      HeadlessSession session(o);
      warmUp(session);
      const MeshSummary& m = session.state().mesh_summary;
      large = "the mesh stage of `" + name(st.sample) + "` with --max-size " + fmt("%g", st.large_max_size) +
              ": " + std::to_string(m.triangles) + " triangles, " + std::to_string(m.nodes) +
              " nodes, fill and wireframe shown";
      frames.push_back(timeFrames(session, st, "mesh (large)", "none", false, false));
      frames.push_back(timeFrames(session, st, "mesh (large)", "sweep", true, false));
      frames.push_back(timeFrames(session, st, "mesh (large)", "pan", false, false, true));
      frames.push_back(timeFrames(session, st, "mesh (large)", "zoom", false, false, false, true));
      std::cerr << "mesh (large) done\n";
    }
    std::vector<LatencyRow> latency;
    const std::vector<double> angles{150, 180, 120, 170, 135, 160, 100, 175, 140, 165, 110, 155};
    const std::vector<double> sizes{0.4, 0.5, 0.35, 0.45, 0.3, 0.55, 0.4, 0.6, 0.35, 0.5, 0.45, 0.3};
    for (Stage stage : {Stage::Mat, Stage::Regions, Stage::Mesh}) {
      if (!chosen(stage)) continue;
      HeadlessSession session(sessionOptions(st, st.glyph, stage));
      warmUp(session);
      const std::string label = stageName(stage);
      latency.push_back(timeChanges(session, st, label + ", TA", thresholdAngle, angles));
      if (stage == Stage::Mesh) latency.push_back(timeChanges(session, st, label + ", F", sizeFactor, sizes));
    }

    const std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    const std::string machine = "- machine: " + std::to_string(std::thread::hardware_concurrency()) +
                                " CPUs (" + firstLine("/proc/cpuinfo", "model name") + "), " + renderer +
                                ", LP_NUM_THREADS=" + std::getenv("LP_NUM_THREADS") + "; load average " +
                                fmt("%.2f", load_start) + " at the start, " + fmt("%.2f", loadAverage()) +
                                " at the end (a shared machine: expect noise); " +
                                fmt("%.0f", msSince(t0) / 1000.0) + " s in all\n";
    const std::string body = report(st, why_sample, why_glyph, frames, readback_ms, latency, large, machine);
    std::cout << body;
    if (!no_write) {
      fs::create_directories(out_dir);
      std::ofstream md(out_dir + "/viewer.md");
      md << "# Viewer benchmark\n\nWritten by `bench/viewer_bench.cpp` (`scripts/bench-viewer.sh`) on "
         << date << ".\n\n"
         << body;
      std::cerr << "wrote " << out_dir << "/viewer.md\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "matmesh-bench-viewer: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
