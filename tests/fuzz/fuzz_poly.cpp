// libFuzzer target for the .poly reader: any input must either read or fail with io::Error; any other
// exception, crash or hang is a bug, in the reader or in the pipeline's stages after it.
#include "fuzz_pipeline.hpp"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    matmesh::io::Drawing d = matmesh::io::readPoly(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.poly");
    exercisePipeline(d);
  } catch (const matmesh::io::Error&) {
  }
  return 0;
}
