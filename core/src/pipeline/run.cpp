// Running the pipeline (pipeline.hpp): the stages after preparation — the medial axis transform
// (Gursoy & Patrikalakis section 3), the decomposition into subdomains (4.2.1, 4.2.2) and the fine or
// coarse mesh (4.2.3, 4.2.4) — each over every region, and `rerun`, which keeps the stages before the
// first one whose parameters changed. The stage functions themselves are the library's; this file only
// orders them, times them and turns their `error` fields into the one Error of the result.
#include "stages.hpp"

#include <algorithm>

namespace matmesh::pipeline {

const char* stageName(Stage s) {
  switch (s) {
    case Stage::Prepare: return "prepare";
    case Stage::Mat: return "mat";
    case Stage::Decompose: return "decompose";
    case Stage::Mesh: return "mesh";
  }
  return "?";
}

namespace detail {

void fail(Result& r, Stage stage, int region, const std::string& prefix, const std::string& what) {
  if (r.error) return;
  r.error = Error{stage, r.source.file, region, what, r.source.file + ": " + prefix + what};
}

namespace {

std::string ofRegion(const char* stage, size_t k) {
  return std::string(stage) + " of region " + std::to_string(k + 1) + ": ";
}

// Runs `compute` (which returns the region's error, "" for none) on every region, timing each into its
// `seconds` field of the stage.
template <class Compute>
bool eachRegion(Result& r, Stage stage, const char* what, double StageSeconds::*seconds, Compute compute) {
  for (size_t k = 0; k < r.regions.size(); ++k) {
    const auto t0 = Clock::now();
    const std::string error = compute(r.regions[k]);
    r.regions[k].seconds.*seconds = secondsSince(t0);
    if (!error.empty()) fail(r, stage, static_cast<int>(k), ofRegion(what, k), error);
  }
  return r.ok();
}

}  // namespace

bool medialAxes(Result& r) {
  return eachRegion(r, Stage::Mat, "medial axis", &StageSeconds::mat, [&](Region& region) {
    region.axis = computeMedialAxis(region.shape, r.params.mat);
    return region.axis.error;
  });
}

bool decomposeRegions(Result& r) {
  return eachRegion(r, Stage::Decompose, "decomposition", &StageSeconds::decompose, [&](Region& region) {
    // A coarse mesh has one second-order cell per subdomain: its decomposition keeps every piece as the
    // axis gives it (the processing rules merge pieces on one side of a branch only).
    DecomposeParams params = r.params.decompose;
    if (r.params.output.coarse) params.merge_narrow = false;
    region.decomposition = decompose(region.axis, params);
    return region.decomposition.error;
  });
}

bool meshRegions(Result& r) {
  if (r.params.output.coarse)
    return eachRegion(r, Stage::Mesh, "coarse mesh", &StageSeconds::mesh, [&](Region& region) {
      region.coarse = coarseMesh(region.axis, region.decomposition);
      return region.coarse.error;
    });
  return eachRegion(r, Stage::Mesh, "mesh", &StageSeconds::mesh, [&](Region& region) -> std::string {
    region.mesh = meshDecomposition(region.axis, region.decomposition, r.params.mesh);
    if (!region.mesh.error.empty()) return region.mesh.error;
    // A mesh that is not a conforming triangulation of the region is an error, never an output.
    const std::vector<std::string> problems =
        checkMesh(region.mesh, region.shape, 1e-8 * region.shape.boundingBox().diagonal(), 1e-8);
    if (problems.empty()) return "";
    region.mesh = {};
    return "the mesh failed its own check (" + problems.front() + "); please report this input";
  });
}

}  // namespace detail

namespace {

// DecomposeParams is the decomposition's contract (decompose.hpp) and has no operator== of its own.
// Drops the results of stage s and every later one (and an error, which belongs to the first stage not
// complete, hence to one of them).
void dropFrom(Result& r, int s) {
  const auto dropped = [&](Stage t) { return s <= static_cast<int>(t); };
  for (int t = s; t < kStageCount; ++t) r.computed_by[t] = 0;
  r.stages_done = std::min(r.stages_done, s);
  if (s < kStageCount) r.error.reset();
  if (dropped(Stage::Prepare)) {
    r.regions.clear();
    r.warnings.clear();
    r.seconds = {};
    return;
  }
  for (Region& region : r.regions) {
    if (dropped(Stage::Mat)) region.axis = {}, region.seconds.mat = 0;
    if (dropped(Stage::Decompose)) region.decomposition = {}, region.seconds.decompose = 0;
    if (dropped(Stage::Mesh)) region.mesh = {}, region.coarse = {}, region.seconds.mesh = 0;
  }
  if (dropped(Stage::Mat)) r.seconds.mat = 0;
  if (dropped(Stage::Decompose)) r.seconds.decompose = 0;
  if (dropped(Stage::Mesh)) r.seconds.mesh = 0;
}

// Runs stages `from` to params.until.
void runFrom(Result& r, int from) {
  using detail::Clock;
  for (int s = from; s <= static_cast<int>(r.params.until); ++s) {
    const auto t0 = Clock::now();
    bool ok = false;
    switch (static_cast<Stage>(s)) {
      case Stage::Prepare:
        ok = detail::prepare(r);
        r.seconds.prepare = detail::secondsSince(t0) - r.seconds.read;
        break;
      case Stage::Mat:
        ok = detail::medialAxes(r);
        r.seconds.mat = detail::secondsSince(t0);
        break;
      case Stage::Decompose:
        ok = detail::decomposeRegions(r);
        r.seconds.decompose = detail::secondsSince(t0);
        break;
      case Stage::Mesh:
        ok = detail::meshRegions(r);
        r.seconds.mesh = detail::secondsSince(t0);
        break;
    }
    r.computed_by[s] = r.run_id;
    if (!ok) return;
    r.stages_done = s + 1;
  }
}

}  // namespace

std::optional<Stage> firstChangedStage(const Params& a, const Params& b) {
  if (!(a.prepare == b.prepare)) return Stage::Prepare;
  if (!(a.mat == b.mat)) return Stage::Mat;
  if (!(a.decompose == b.decompose) || a.output.coarse != b.output.coarse) return Stage::Decompose;
  if (!(a.mesh == b.mesh) || !(a.output == b.output)) return Stage::Mesh;
  return std::nullopt;
}

Result run(Source source, const Params& params) {
  Result r;
  r.source = std::move(source);
  r.params = params;
  r.run_id = 1;
  runFrom(r, 0);
  return r;
}

namespace {

// The first stage a rerun of `previous` with `params` computes (kStageCount when none).
int firstToRun(const Result& previous, const Params& params) {
  int from = previous.stages_done;
  if (const auto changed = firstChangedStage(previous.params, params))
    from = std::min(from, static_cast<int>(*changed));
  return std::min(from, static_cast<int>(params.until) + 1);
}

}  // namespace

Result rerun(Result&& previous, const Params& params) {
  const int from = firstToRun(previous, params);
  Result r = std::move(previous);
  dropFrom(r, from);
  r.params = params;
  ++r.run_id;
  runFrom(r, from);
  return r;
}

Result rerun(const Result& previous, const Params& params) {
  const int from = firstToRun(previous, params);
  const auto kept = [&](Stage s) { return static_cast<int>(s) < from; };
  Result r;
  r.source = previous.source;
  r.params = previous.params;
  r.stages_done = previous.stages_done;
  r.run_id = previous.run_id;
  r.computed_by = previous.computed_by;
  r.error = previous.error;
  r.seconds = previous.seconds;
  if (kept(Stage::Prepare)) {
    r.warnings = previous.warnings;
    r.regions.reserve(previous.regions.size());
    for (const Region& p : previous.regions) {
      Region& region = r.regions.emplace_back();
      region.input = p.input;
      region.shape = p.shape;
      region.seconds = p.seconds;
      if (kept(Stage::Mat)) region.axis = p.axis;
      if (kept(Stage::Decompose)) region.decomposition = p.decomposition;
      if (kept(Stage::Mesh)) region.mesh = p.mesh, region.coarse = p.coarse;
    }
  }
  return rerun(std::move(r), params);
}

}  // namespace matmesh::pipeline
