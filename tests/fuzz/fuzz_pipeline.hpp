// What every fuzz target does with a drawing that read: the pipeline (pipeline.hpp) from the drawing on —
// preparation (tidy, validate, sort into regions, approximate), then the medial axis and the offset
// contours of small inputs — none of which may crash, hang or throw on anything a reader returns.
#pragma once

#include <matmesh/pipeline.hpp>

#include <algorithm>
#include <utility>

inline void exercisePipeline(matmesh::io::Drawing d) {
  using namespace matmesh;
  pipeline::Params params;
  params.until = pipeline::Stage::Prepare;
  pipeline::Result r = pipeline::run({"fuzz", std::move(d)}, params);
  if (!r.ok()) return;
  // Small inputs only, so that a run stays fast.
  size_t n = 0;
  for (const pipeline::Region& region : r.regions) {
    n += region.shape.outer.elements.size();
    for (const Loop& h : region.shape.holes) n += h.elements.size();
  }
  if (n > 400) return;
  params.until = pipeline::Stage::Mat;
  r = pipeline::rerun(std::move(r), params);
  for (const pipeline::Region& region : r.regions) {
    // The engine checks its own invariants and says so: a finding for the fuzzer, not a crash. Any other
    // engine error is allowed (it names the place).
    if (region.axis.error.rfind("inconsistent", 0) == 0) __builtin_trap();
    if (!region.axis.error.empty()) continue;
    double h = 0;
    for (const auto& stage : region.axis.stages) h = std::max(h, stage.h);
    offsetContours(region.axis, h / 2);
  }
}
