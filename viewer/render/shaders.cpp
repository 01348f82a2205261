// Looking up embedded shaders by file name (shaders.hpp).
#include "render/shaders.hpp"

#include <stdexcept>
#include <string>

namespace matmesh::viewer {

std::string_view shaderSource(std::string_view name) {
  for (const ShaderSource& s : embeddedShaders())
    if (s.name == name) return s.text;
  throw std::runtime_error("no embedded shader named " + std::string(name));
}

}  // namespace matmesh::viewer
