// libFuzzer target for the .dxf reader: any input must either read or fail with io::Error; any other
// exception, crash or hang is a bug (libdime included: the reader must never hand it input that
// crashes it). Reading succeeded → the load pipeline's checks must not crash.
#include <cstdint>
#include <matmesh/io.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    matmesh::io::Drawing d = matmesh::io::readDxf(text, "fuzz.dxf");
    matmesh::Box box;
    for (const auto& l : d.loops) box.add(l.boundingBox());
    matmesh::tidy(d.loops, box.diagonal());
    if (!matmesh::hasErrors(matmesh::validateLoops(d.loops, box.diagonal())))
      matmesh::assembleRegions(d.loops);
  } catch (const matmesh::io::Error&) {
  }
  return 0;
}
