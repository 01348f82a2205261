// The stages of the pipeline (pipeline.hpp) as run.cpp calls them: each fills its part of every region
// of a result whose earlier stages are complete, records its own times, and on failure sets the result's
// error (for the first region that failed; the other regions are still computed, so the viewer can draw
// them) and returns false.
#pragma once

#include <matmesh/pipeline.hpp>

#include <chrono>
#include <string>

namespace matmesh::pipeline::detail {

bool prepare(Result& r);
bool medialAxes(Result& r);
bool decomposeRegions(Result& r);
bool meshRegions(Result& r);

/// Records an error of `stage` unless the result already has one: `what` as the stage says it, and the
/// line "FILE: prefix + what".
void fail(Result& r, Stage stage, int region, const std::string& prefix, const std::string& what);

using Clock = std::chrono::steady_clock;
inline double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace matmesh::pipeline::detail
