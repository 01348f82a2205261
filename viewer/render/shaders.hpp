// The GLSL sources of shaders/, embedded into the binary at build time (cmake/embed_shaders.cmake).
#pragma once

#include <string_view>
#include <vector>

namespace matmesh::viewer {

struct ShaderSource {
  std::string_view name;  // file name in shaders/, e.g. "line.vert.glsl"
  std::string_view text;
};

/// Every embedded shader, sorted by name.
const std::vector<ShaderSource>& embeddedShaders();

/// The text of shaders/`name`; throws std::runtime_error when there is no such shader.
std::string_view shaderSource(std::string_view name);

}  // namespace matmesh::viewer
