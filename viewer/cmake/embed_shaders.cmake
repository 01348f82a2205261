# Embeds the GLSL shaders into the viewer: writes OUTPUT, a C++ source that defines
# matmesh::viewer::embeddedShaders() with every SHADER_DIR/*.glsl as a raw string literal keyed by its
# file name, so the binaries run from any folder. viewer/CMakeLists.txt runs this at build time
# (cmake -P), with the shader files as dependencies, so editing a shader rebuilds the viewer.
file(GLOB shaders ${SHADER_DIR}/*.glsl)
list(SORT shaders)
set(entries "")
foreach(path ${shaders})
  file(READ ${path} text)
  get_filename_component(name ${path} NAME)
  string(FIND "${text}" ")glsl\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${path} contains the raw string delimiter )glsl\"")
  endif()
  string(APPEND entries "      {\"${name}\", R\"glsl(${text})glsl\"},\n")
endforeach()
set(source "// Generated from shaders/*.glsl by viewer/cmake/embed_shaders.cmake at build time: do not edit.
#include \"render/shaders.hpp\"

namespace matmesh::viewer {

const std::vector<ShaderSource>& embeddedShaders() {
  static const std::vector<ShaderSource> shaders = {
${entries}  };
  return shaders;
}

}  // namespace matmesh::viewer
")
# Only touch the file when it changes, so an unrelated rebuild does not recompile it.
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT "${old}" STREQUAL "${source}")
  file(WRITE ${OUTPUT} "${source}")
endif()
