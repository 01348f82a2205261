// matmesh-bench-mat: our medial axis (computeMedialAxis, every stage included) against Boost.Polygon's
// segment Voronoi diagram and CGAL's Segment Delaunay graph on identical inputs (inputs.hpp),
// single-threaded. Each run is a forked child (isolate.hpp) that builds its input, times only the
// algorithm and reports its peak memory; the median of the runs is reported. Prints a markdown table
// and writes it, with a JSON of every run, to bench/results/mat.md and mat.json.
#include <sys/utsname.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>
#include <matmesh/validate.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inputs.hpp"
#include "isolate.hpp"
#include "peers.hpp"

#ifndef MATMESH_BENCH_RESULTS_DIR
#define MATMESH_BENCH_RESULTS_DIR "bench/results"
#endif

using namespace matmesh;
using namespace matmesh::bench;

namespace {

enum class Algorithm { Ours, Boost, Cgal };
constexpr Algorithm kAlgorithms[] = {Algorithm::Ours, Algorithm::Boost, Algorithm::Cgal};

const char* algorithmName(Algorithm a) {
  switch (a) {
    case Algorithm::Ours:
      return "ours";
    case Algorithm::Boost:
      return "boost";
    case Algorithm::Cgal:
      return "cgal";
  }
  return "?";
}

struct Options {
  std::vector<size_t> sizes;
  size_t min_n = 1000, max_n = 1000000;
  size_t cgal_min = 10000, cgal_max = 100000;
  std::vector<std::string> families;
  std::vector<std::string> algorithms{"ours", "boost", "cgal"};
  // runs_small at n <= 1e4, where a run takes a fraction of a second and the shared machine's noise
  // (runs of one input differing by half, in two clusters) would decide a median of five; runs_large
  // at n >= 1e6.
  int runs = 5, runs_small = 11, runs_large = 3;
  double timeout_s = 300;
  uint64_t seed = 1;
  std::string cgal_traits = "filtered";
  std::string out_dir = MATMESH_BENCH_RESULTS_DIR;
  bool write = true;
  bool validate = true;
  bool grid_coordinates = false;
  std::string dump_dir;
};

// One algorithm at one (family, n).
struct Cell {
  bool ran = false;
  Outcome::Status status = Outcome::Status::Ok;
  std::string message, info, skipped;
  double failed_after_s = 0.0;  // Error: how long the algorithm ran before it gave up
  std::vector<Outcome> runs;

  bool ok() const { return ran && status == Outcome::Status::Ok && !runs.empty(); }
  static double medianOf(std::vector<double> t) {
    std::sort(t.begin(), t.end());
    const size_t k = t.size();
    return k == 0 ? 0.0 : k % 2 ? t[k / 2] : 0.5 * (t[k / 2 - 1] + t[k / 2]);
  }
  double median() const {
    std::vector<double> t;
    for (const auto& r : runs) t.push_back(r.seconds);
    return medianOf(std::move(t));
  }
  // The median over the runs of this one's time over `other`'s in the same round. The two run one after
  // the other, so the ratio of a round is taken in one state of the shared machine, whose speed drifts
  // over minutes (measured in one sweep: CGAL's five runs of one input 11.6 to 19.1 s).
  double pairedRatio(const Cell& other) const {
    std::vector<double> q;
    for (size_t k = 0; k < runs.size() && k < other.runs.size(); ++k) {
      if (other.runs[k].seconds > 0) q.push_back(runs[k].seconds / other.runs[k].seconds);
    }
    return medianOf(std::move(q));
  }
  // The largest peak over the runs, above the resident set at the algorithm's start.
  double extraMb() const {
    double m = 0;
    for (const auto& r : runs) m = std::max(m, r.extraMb());
    return m;
  }
  double baselineMb() const { return runs.empty() ? 0.0 : runs.front().baseline_mb; }
};

struct Row {
  Family family = Family::Star;
  size_t n = 0;  // the size parameter
  size_t elements = 0, segments = 0;
  uint64_t seed = 0;
  std::string validation;  // "" valid, otherwise the first problem
  Cell cells[3];
  Cell& cell(Algorithm a) { return cells[static_cast<int>(a)]; }
  const Cell& cell(Algorithm a) const { return cells[static_cast<int>(a)]; }
  // R (ours / Boost, the ratio of the medians) and R paired, where both ran; else 0 and 0.
  std::pair<double, double> ratios() const {
    const Cell &ours = cell(Algorithm::Ours), &boost = cell(Algorithm::Boost);
    if (!ours.ok() || !boost.ok() || !(boost.median() > 0)) return {0.0, 0.0};
    return {ours.median() / boost.median(), ours.pairedRatio(boost)};
  }
};

std::string readFirst(const char* path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) == 0) {
      const size_t colon = line.find(':');
      if (colon == std::string::npos) continue;
      const size_t start = line.find_first_not_of(" \t", colon + 1);
      return start == std::string::npos ? "" : line.substr(start);
    }
  }
  return "";
}

struct Machine {
  long nproc = 0;
  std::string cpu, memory, kernel, compiler, date;
  double load_start = 0, load_end = 0;
};

Machine machine() {
  Machine m;
  m.nproc = sysconf(_SC_NPROCESSORS_ONLN);
  m.cpu = readFirst("/proc/cpuinfo", "model name");
  m.memory = readFirst("/proc/meminfo", "MemTotal");
  utsname u{};
  if (uname(&u) == 0) m.kernel = std::string(u.sysname) + " " + u.release + " " + u.machine;
#if defined(__clang__)
  m.compiler = "clang " __VERSION__;
#elif defined(__GNUC__)
  m.compiler = "GCC " __VERSION__;
#endif
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  m.date = buf;
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) m.load_start = load[0];
  return m;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string seconds(double s) {
  if (s >= 100) return fmt("%.0f", s);
  if (s >= 10) return fmt("%.1f", s);
  if (s >= 1) return fmt("%.2f", s);
  if (s >= 0.001) return fmt("%.4f", s);
  return fmt("%.6f", s);
}

std::string timeCell(const Cell& c) {
  if (!c.skipped.empty()) return "–";
  if (!c.ran) return "";
  if (!c.ok()) return std::string("**") + statusName(c.status) + "**";
  return seconds(c.median());
}

double nlogn(size_t n) {
  return static_cast<double>(n) * std::log2(static_cast<double>(std::max<size_t>(n, 2)));
}

std::string familyTitle(Family f) {
  switch (f) {
    case Family::Star:
      return "star: one random star polygon";
    case Family::PlateSquares:
      return "plate-squares: a square plate with g×g square holes";
    case Family::PlatePolygons:
      return "plate-polygons: a square plate with g×g jittered star hexagons";
    case Family::PlateCircles:
      return "plate-circles: a square plate with g×g full-circle holes (n/4 arcs)";
    case Family::BentStar:
      return "bent-star: the star polygon with every edge bent into an arc";
  }
  return "";
}

std::string markdown(const std::vector<Row>& rows, const std::vector<Family>& families, const Machine& m,
                     const Options& o, double total_s) {
  std::ostringstream os;
  os << "# Medial axis benchmark\n\n";
  os << "Written by `bench/mat_bench.cpp` (`scripts/bench.sh`) on " << m.date << ".\n\n";
  os << "- machine: " << m.nproc << " CPUs (" << m.cpu << "), " << m.memory << ", " << m.kernel
     << "; load average " << fmt("%.2f", m.load_start) << " at the start, " << fmt("%.2f", m.load_end)
     << " at the end (a shared machine: expect noise)\n";
  os << "- compiler: " << m.compiler << "; Boost " << boostVersion() << ", CGAL " << cgalVersion() << "\n";
  os << "- CGAL traits: "
     << cgalTraitsName(o.cgal_traits == "inexact" ? CgalTraits::Inexact : CgalTraits::Filtered) << "\n";
  os << "- median of " << o.runs << " runs (" << o.runs_small << " at n ≤ 10⁴, " << o.runs_large
     << " at n ≥ 10⁶), each in a forked child; "
     << "seed " << o.seed << "; timeout " << o.timeout_s << " s per run; whole benchmark "
     << fmt("%.0f", total_s) << " s\n";
  os << "- n: our boundary elements (lines or arcs); segments: what Boost and CGAL get (the same lines, "
        "or the arcs sampled within 1e-4 of the diagonal)\n";
  os << "- coordinates: every vertex on an integer grid of 2^30 (Boost and CGAL get the integers); our "
        "engine gets "
     << (o.grid_coordinates ? "the same integers" : "the same grid times 2^-30 (exact: unit coordinates)")
     << "\n";
  os << "- ours = `computeMedialAxis` (default parameters, everything included); Boost = "
        "`construct_voronoi` only; CGAL = `insert_segments` only\n";
  os << "- R = ours/Boost: the ratio of the medians; R paired: the median of the rounds' ratios (ours and "
        "Boost run one after the other in each round, so that each ratio is taken in one state of the "
        "machine, whose speed drifts over minutes)\n";
  os << "- peak MB: the largest rise of the resident set above its level at the algorithm's start "
        "(input excluded), over the runs\n\n";
  std::vector<std::string> notes;
  for (Family f : families) {
    os << "## " << familyTitle(f) << "\n\n";
    os << "| n | segments | ours s | Boost s | CGAL s | R = ours/Boost | R paired | ours ns/(n log₂ n) | "
          "peak MB ours / Boost / CGAL |\n";
    os << "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    double lo = 1e300, hi = 0, worst_r = 0, worst_paired = 0;
    int measured = 0;
    for (const Row& r : rows) {
      if (r.family != f) continue;
      const Cell &ours = r.cell(Algorithm::Ours), &boost = r.cell(Algorithm::Boost),
                 &cgal = r.cell(Algorithm::Cgal);
      const auto [rm, rp] = r.ratios();
      std::string ratio, paired, per;
      if (rm > 0) ratio = fmt("%.2f", rm), paired = fmt("%.2f", rp);
      if (ours.ok()) {
        const double ns = ours.median() * 1e9 / nlogn(r.elements);
        per = fmt("%.1f", ns);
        if (r.n >= 10000) {
          lo = std::min(lo, ns), hi = std::max(hi, ns), ++measured;
          worst_r = std::max(worst_r, rm), worst_paired = std::max(worst_paired, rp);
        }
      }
      auto mb = [](const Cell& c) { return c.ok() ? fmt("%.1f", c.extraMb()) : std::string("–"); };
      os << "| " << r.elements << " | " << r.segments << " | " << timeCell(ours) << " | " << timeCell(boost)
         << " | " << timeCell(cgal) << " | " << ratio << " | " << paired << " | " << per << " | " << mb(ours)
         << " / " << mb(boost) << " / " << mb(cgal) << " |\n";
      for (Algorithm a : kAlgorithms) {
        const Cell& c = r.cell(a);
        const std::string where = std::string(algorithmName(a)) + ", " + familyName(f) +
                                  ", n = " + std::to_string(r.elements) + " (size " + std::to_string(r.n) +
                                  ", seed " + std::to_string(r.seed) + ")";
        if (c.ran && !c.ok()) {
          const std::string after =
              c.status == Outcome::Status::Error ? " after " + seconds(c.failed_after_s) + " s" : "";
          notes.push_back(where + ": " + statusName(c.status) + after + ": " + c.message);
        }
        if (!c.skipped.empty()) notes.push_back(where + ": skipped, " + c.skipped);
      }
      if (!r.validation.empty()) {
        notes.push_back(std::string("input ") + familyName(f) + ", n = " + std::to_string(r.elements) +
                        " does not validate: " + r.validation);
      }
    }
    if (measured >= 2) {
      os << "\nFrom n = 10⁴ up: ours ns/(n log₂ n) between " << fmt("%.1f", lo) << " and " << fmt("%.1f", hi)
         << " (±" << fmt("%.0f", 100 * (hi - lo) / (hi + lo)) << " % about the middle)";
      if (worst_r > 0)
        os << ", largest R " << fmt("%.2f", worst_r) << " (paired " << fmt("%.2f", worst_paired) << ")";
      os << ".\n";
    }
    os << "\n";
  }
  if (!notes.empty()) {
    os << "## Failures and notes\n\n";
    for (const auto& n : notes) os << "- " << n << "\n";
    os << "\n";
  }
  return os.str();
}

nlohmann::ordered_json toJson(const std::vector<Row>& rows, const Machine& m, const Options& o,
                              double total_s) {
  nlohmann::ordered_json j;
  j["format"] = "matmesh-bench-mat";
  j["date"] = m.date;
  j["machine"] = {{"nproc", m.nproc},      {"cpu", m.cpu},           {"memory", m.memory},
                  {"kernel", m.kernel},    {"compiler", m.compiler}, {"load_start", m.load_start},
                  {"load_end", m.load_end}};
  j["versions"] = {{"boost", boostVersion()}, {"cgal", cgalVersion()}};
  j["options"] = {{"runs", o.runs},
                  {"runs_small", o.runs_small},
                  {"runs_large", o.runs_large},
                  {"timeout_s", o.timeout_s},
                  {"seed", o.seed},
                  {"cgal_traits", o.cgal_traits},
                  {"cgal_min", o.cgal_min},
                  {"cgal_max", o.cgal_max}};
  j["total_seconds"] = total_s;
  auto& results = j["results"] = nlohmann::ordered_json::array();
  for (const Row& r : rows) {
    nlohmann::ordered_json row;
    row["family"] = familyName(r.family);
    row["size"] = r.n;
    row["elements"] = r.elements;
    row["segments"] = r.segments;
    row["seed"] = r.seed;
    row["valid"] = r.validation.empty();
    if (!r.validation.empty()) row["validation"] = r.validation;
    for (Algorithm a : kAlgorithms) {
      const Cell& c = r.cell(a);
      if (!c.ran && c.skipped.empty()) continue;
      nlohmann::ordered_json cj;
      if (!c.skipped.empty()) {
        cj["status"] = "skipped";
        cj["message"] = c.skipped;
      } else {
        cj["status"] = statusName(c.status);
        if (!c.message.empty()) cj["message"] = c.message;
        if (c.status == Outcome::Status::Error) cj["failed_after_s"] = c.failed_after_s;
        if (c.ok()) {
          cj["median_s"] = c.median();
          cj["ns_per_n_log2_n"] = c.median() * 1e9 / nlogn(a == Algorithm::Ours ? r.elements : r.segments);
          cj["peak_extra_mb"] = c.extraMb();
          cj["baseline_mb"] = c.baselineMb();
        }
        auto& runs = cj["runs"] = nlohmann::ordered_json::array();
        for (const auto& o2 : c.runs) {
          runs.push_back({{"s", o2.seconds},
                          {"peak_mb", o2.peak_mb},
                          {"baseline_mb", o2.baseline_mb},
                          {"peak_reset", o2.peak_reset}});
        }
        if (!c.info.empty()) cj["info"] = c.info;
      }
      row[algorithmName(a)] = cj;
    }
    if (const auto [rm, rp] = r.ratios(); rm > 0) {
      row["R"] = rm;
      row["R_paired"] = rp;
    }
    results.push_back(row);
  }
  return j;
}

std::string runOnce(Algorithm a, Family f, size_t n, const Options& o, CgalTraits traits, Probe& probe) {
  Input in = makeInput(f, n, o.seed, o.grid_coordinates);
  if (a == Algorithm::Ours) {
    in.loops = {};
    probe.start();
    const MedialAxis m = computeMedialAxis(in.shape);
    probe.stop();
    probe.info = "branches " + std::to_string(m.branches.size()) + ", branch points " +
                 std::to_string(m.branch_points.size());
    return m.error;
  }
  in.shape = {};
  return a == Algorithm::Boost ? runBoostVoronoi(in.loops, probe) : runCgalSdg(in.loops, traits, probe);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"matmesh-bench-mat: our medial axis against Boost.Polygon and CGAL on identical inputs"};
  app.add_option("--sizes", o.sizes,
                 "size parameters to run (default: 1e3, 1e4, 1e5, 1e6 within --min/--max)")
      ->delimiter(',');
  app.add_option("--min", o.min_n, "smallest size parameter")->capture_default_str();
  app.add_option("--max", o.max_n, "largest size parameter")->capture_default_str();
  app.add_option("--cgal-min", o.cgal_min, "smallest size CGAL runs at")->capture_default_str();
  app.add_option("--cgal-max", o.cgal_max, "largest size CGAL runs at")->capture_default_str();
  std::string family_help = "families (default all):";
  for (Family f : allFamilies()) family_help += std::string(" ") + familyName(f);
  app.add_option("--families", o.families, family_help)->delimiter(',');
  app.add_option("--algorithms", o.algorithms, "which of ours, boost, cgal to run")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--runs", o.runs, "runs per measurement (median)")->capture_default_str();
  app.add_option("--runs-small", o.runs_small, "runs per measurement at n <= 1e4")->capture_default_str();
  app.add_option("--runs-large", o.runs_large, "runs per measurement at n >= 1e6")->capture_default_str();
  app.add_option("--timeout", o.timeout_s, "seconds before one run is killed")->capture_default_str();
  app.add_option("--seed", o.seed, "base seed of the random inputs")->capture_default_str();
  app.add_option("--cgal-traits", o.cgal_traits, "filtered (exact) or inexact")
      ->check(CLI::IsMember({"filtered", "inexact"}))
      ->capture_default_str();
  app.add_option("--out", o.out_dir, "directory for mat.md and mat.json")->capture_default_str();
  app.add_flag("!--no-write", o.write, "print the table only");
  app.add_flag("!--no-validate", o.validate, "skip validating each input");
  app.add_option("--dump", o.dump_dir, "write each input our engine gets to DIR/<family>-<n>-seed<s>.json");
  app.add_flag(
      "--grid-coordinates", o.grid_coordinates,
      "give our engine the integer grid coordinates (up to 2^30) instead of the grid in unit coordinates");
  CLI11_PARSE(app, argc, argv);

  std::vector<Family> families;
  if (o.families.empty()) families = allFamilies();
  for (const auto& name : o.families) {
    const auto f = parseFamily(name);
    if (!f) {
      std::cerr << "error: unknown family '" << name << "' (" << family_help << ")\n";
      return 2;
    }
    families.push_back(*f);
  }
  bool enabled[3] = {false, false, false};
  for (const auto& name : o.algorithms) {
    bool found = false;
    for (Algorithm a : kAlgorithms) {
      if (name == algorithmName(a)) enabled[static_cast<int>(a)] = found = true;
    }
    if (!found) {
      std::cerr << "error: unknown algorithm '" << name << "' (ours, boost, cgal)\n";
      return 2;
    }
  }
  if (o.sizes.empty()) {
    for (size_t n : {1000, 10000, 100000, 1000000}) {
      if (n >= o.min_n && n <= o.max_n) o.sizes.push_back(n);
    }
  }
  const CgalTraits traits = o.cgal_traits == "inexact" ? CgalTraits::Inexact : CgalTraits::Filtered;

  if (!o.dump_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.dump_dir, ec);
  }
  Machine m = machine();
  const auto t_start = std::chrono::steady_clock::now();
  std::vector<Row> rows;
  for (Family f : families) {
    std::string gave_up[3];  // after a timeout, larger sizes of that family are skipped
    for (size_t n : o.sizes) {
      Row row;
      row.family = f;
      row.n = n;
      row.seed = o.seed;
      // The input's counts and its validation, untimed, in a child of its own.
      const Outcome stats = runIsolated(
          [&](Probe& probe) {
            const Input in = makeInput(f, n, o.seed, o.grid_coordinates);
            std::string verdict;
            if (o.validate) {
              for (const auto& issue : validate(normalize(in.shape))) {
                if (issue.severity == Issue::Severity::Error) {
                  verdict = issue.message();
                  break;
                }
              }
            }
            probe.info = std::to_string(in.elements()) + " " + std::to_string(in.segments()) + " " + verdict;
            if (!o.dump_dir.empty()) {
              const auto path =
                  std::filesystem::path(o.dump_dir) / (std::string(familyName(f)) + "-" + std::to_string(n) +
                                                       "-seed" + std::to_string(o.seed) + ".json");
              std::ofstream out(path);
              io::writeJson(out, {in.shape});
              if (!out) return "cannot write " + path.string();
            }
            return std::string();
          },
          o.timeout_s);
      if (stats.status != Outcome::Status::Ok) {
        std::cerr << familyName(f) << " n=" << n << ": input generation failed: " << stats.message << "\n";
        continue;
      }
      {
        std::istringstream is(stats.info);
        is >> row.elements >> row.segments;
        std::getline(is >> std::ws, row.validation);
      }
      std::cerr << familyName(f) << " size " << n << ": " << row.elements << " elements, " << row.segments
                << " segments" << (row.validation.empty() ? "" : ", INVALID: " + row.validation) << "\n";
      const int runs = n >= 1000000 ? o.runs_large : n <= 10000 ? o.runs_small : o.runs;
      for (int run = 0; run < runs; ++run) {
        // Algorithms alternate within each round so that a noisy spell hits all of them alike.
        for (Algorithm a : kAlgorithms) {
          const int ai = static_cast<int>(a);
          Cell& c = row.cell(a);
          if (!enabled[ai]) continue;
          if (a == Algorithm::Cgal && (n < o.cgal_min || n > o.cgal_max)) continue;
          if (c.ran && !c.ok()) continue;
          if (!gave_up[ai].empty()) {
            c.skipped = gave_up[ai];
            continue;
          }
          const Outcome out =
              runIsolated([&](Probe& probe) { return runOnce(a, f, n, o, traits, probe); }, o.timeout_s);
          c.ran = true;
          c.status = out.status;
          c.message = out.message;
          c.failed_after_s = out.seconds;
          if (!out.info.empty()) c.info = out.info;
          std::cerr << "  " << algorithmName(a) << " run " << run + 1 << "/" << runs << ": ";
          if (out.status == Outcome::Status::Ok) {
            c.runs.push_back(out);
            std::cerr << seconds(out.seconds) << " s, +" << fmt("%.1f", out.extraMb()) << " MB (" << out.info
                      << ")\n";
          } else {
            std::cerr << statusName(out.status) << ": " << out.message << "\n";
            if (out.status == Outcome::Status::Timeout) {
              gave_up[ai] = "a run at size " + std::to_string(n) + " took over " +
                            std::to_string(static_cast<int>(o.timeout_s)) + " s";
            }
          }
        }
      }
      rows.push_back(std::move(row));
    }
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) m.load_end = load[0];

  const std::string md = markdown(rows, families, m, o, total_s);
  std::cout << md;
  if (o.write) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    const std::filesystem::path dir(o.out_dir);
    std::ofstream(dir / "mat.md") << md;
    std::ofstream(dir / "mat.json") << toJson(rows, m, o, total_s).dump(2) << "\n";
    std::cerr << "wrote " << (dir / "mat.md").string() << " and " << (dir / "mat.json").string() << "\n";
  }
  std::cerr << "benchmark took " << fmt("%.0f", total_s) << " s\n";
  return 0;
}
