// libFuzzer target for the .json reader: any input must either read or fail with io::Error; any other
// exception, crash or hang is a bug. Reading succeeded → the load pipeline's checks must not crash.
#include <matmesh/io.hpp>

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    matmesh::io::Drawing d = matmesh::io::readJson(text, "fuzz.json");
    for (auto& s : d.regions) {
      matmesh::tidy(s);
      matmesh::validate(s);
    }
    if (!d.loops.empty()) {
      matmesh::Box box;
      for (const auto& l : d.loops) box.add(l.boundingBox());
      matmesh::tidy(d.loops, box.diagonal());
      if (!matmesh::hasErrors(matmesh::validateLoops(d.loops, box.diagonal()))) matmesh::assembleRegions(d.loops);
    }
  } catch (const matmesh::io::Error&) {
  }
  return 0;
}
