// What every reader's fuzz target does with a drawing that read: the load pipeline's own steps (tidy,
// validate, sort into regions), which must not crash or throw on anything a reader returns.
#pragma once

#include <matmesh/io.hpp>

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
  if (!d.loops.empty() && !matmesh::hasErrors(matmesh::validateLoops(d.loops, box.diagonal())))
    matmesh::assembleRegions(d.loops, d.fill_rule);
}
