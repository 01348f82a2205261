// What every reader's fuzz target does with a drawing that read: the load pipeline's own steps (tidy,
// validate, sort into regions), then the medial axis and offset contours of every valid region, none of
// which may crash, hang or throw on anything a reader returns.
#pragma once

#include <matmesh/approximate.hpp>
#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>

// The medial axis of a valid region, checked by its own invariants; small regions only, so that a run
// stays fast. An engine error is allowed (it names the place); an axis failing its invariants is not.
inline void exerciseMedialAxis(const matmesh::Shape& region) {
  const matmesh::Shape s = matmesh::approximateCurves(region, matmesh::kDefaultCurveTolerance);
  size_t n = s.outer.elements.size();
  for (const auto& h : s.holes) n += h.elements.size();
  if (n > 400) return;
  const matmesh::MedialAxis m = matmesh::computeMedialAxis(s);
  // The engine checks its own invariants and says so: a finding for the fuzzer, not a crash.
  if (m.error.rfind("inconsistent", 0) == 0) __builtin_trap();
  if (!m.error.empty()) return;
  double h = 0;
  for (const auto& stage : m.stages) h = std::max(h, stage.h);
  matmesh::offsetContours(m, h / 2);
}

inline void exercisePipeline(matmesh::io::Drawing& d) {
  for (auto& s : d.regions) {
    matmesh::tidy(s);
    matmesh::validate(s);
  }
  if (d.loops.empty()) return;
  matmesh::Box box;
  for (const auto& l : d.loops) box.add(l.boundingBox());
  matmesh::tidy(d.loops, box.diagonal());
  std::erase_if(d.loops, [](const matmesh::Loop& l) { return l.elements.empty(); });
  if (d.loops.empty() || matmesh::hasErrors(matmesh::validateLoops(d.loops, box.diagonal()))) return;
  for (const auto& region : matmesh::assembleRegions(d.loops, d.fill_rule)) {
    if (!matmesh::hasErrors(matmesh::validate(region))) exerciseMedialAxis(region);
  }
}
