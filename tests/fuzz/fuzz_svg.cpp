// libFuzzer target for the SVG reader (core/src/io/svg*.cpp): any input must give a Drawing or an
// io::Error; any other exception, a crash or a hang is a bug. A Drawing must keep the reader's promises:
// nonempty loops of finite, well-formed elements chained exactly, one origin per loop. The saved corpus
// is tests/fuzz/corpus/svg/; tests/fuzz/svg.dict helps the fuzzer find the syntax.
#include <matmesh/io.hpp>

#include <cstddef>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <string_view>

namespace {

bool wellFormed(const matmesh::Element& e) {
  if (const auto* c = std::get_if<matmesh::Nurbs>(&e)) return c->check().empty();
  if (const auto* a = std::get_if<matmesh::Arc>(&e))
    return std::isfinite(a->radius) && matmesh::isFinite(a->center);
  return matmesh::isFinite(matmesh::startPoint(e)) && matmesh::isFinite(matmesh::endPoint(e));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  matmesh::io::Drawing d;
  try {
    d = matmesh::io::readSvg(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.svg");
  } catch (const matmesh::io::Error&) {
    return 0;
  }
  if (d.loops.empty() || d.loop_origins.size() != d.loops.size()) std::abort();
  for (const auto& l : d.loops) {
    if (l.elements.empty() || l.maxGap() != 0.0) std::abort();
    for (const auto& e : l.elements)
      if (!wellFormed(e)) std::abort();
  }
  return 0;
}
