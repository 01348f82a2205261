// PLACEHOLDER: being written (issue 2).
#include <matmesh/io.hpp>
namespace matmesh::io {
Drawing readSvg(std::string_view, const std::string& name, const Tolerances&) {
  throw Error(name + ": the svg reader is not built yet");
}
}  // namespace matmesh::io
