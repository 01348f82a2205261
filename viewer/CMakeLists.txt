# matmesh-viewer: the visual debugger (DESIGN.md, viewer/; issue 4).
#
# Targets and the boundary each keeps:
#   matmesh_scene     GL-free model of what is drawn (layers, camera, picking, draw mode); links only the
#                     core, so tests/viewer checks it without a GL context.
#   matmesh_render    OpenGL 3.3 core renderer + shaders embedded at build time. Calls GL directly but
#                     links no GL library: each binary brings exactly one (libGL or libOSMesa).
#   matmesh_imgui_gl3 ImGui's OpenGL3 backend compiled from the source Debian ships, with direct GL calls
#                     instead of its own libGL loader, which cannot see an OSMesa context (TOOLCHAIN.md).
#   matmesh_app       the viewer without a platform: state, panels, frames. No GLFW, no GL library.
#   matmesh-viewer    the window: matmesh_app + GLFW + libGL; execs the headless binary for --headless.
#   matmesh_headless, matmesh-viewer-headless
#                     OSMesa off-screen frames: matmesh_app + libOSMesa, never libGL (frames would be black);
#                     the library's HeadlessSession drives a viewer frame by frame for tests/viewer and
#                     bench/ (matmesh-bench-viewer).
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
# Fail here, not at link time, when the GL library found cannot provide the core functions the renderer
# calls directly (a missing -dev package, a GLVND stub without its vendor library).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LIBRARIES OpenGL::GL)
check_cxx_source_compiles([[
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
int main() { glPixelStorei(GL_PACK_ALIGNMENT, 1); return glGetError() == GL_NO_ERROR ? 0 : 1; }]]
  MATMESH_HAVE_GL)
unset(CMAKE_REQUIRED_LIBRARIES)
if(NOT MATMESH_HAVE_GL)
  message(FATAL_ERROR "No OpenGL library links core GL functions (found: ${OPENGL_LIBRARIES}): install "
          "libgl-dev and libopengl-dev (scripts/install-deps.sh), or configure with -DMATMESH_VIEWER=OFF")
endif()
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp)
add_library(matmesh_scene STATIC ${SCENE_SOURCES})
target_include_directories(matmesh_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(matmesh_scene PUBLIC matmesh)

# Shaders: shaders/*.glsl become raw string literals in a generated source, rebuilt when one changes.
file(GLOB SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${EMBEDDED_SHADERS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders/*.glsl"
  VERBATIM)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_library(matmesh_render STATIC ${RENDER_SOURCES} ${EMBEDDED_SHADERS})
target_link_libraries(matmesh_render PUBLIC matmesh_scene PkgConfig::STB)

set(IMGUI_GL3_SOURCE /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${IMGUI_GL3_SOURCE})
  message(FATAL_ERROR "${IMGUI_GL3_SOURCE} is missing: install libimgui-dev (scripts/install-deps.sh)")
endif()
add_library(matmesh_imgui_gl3 STATIC ${IMGUI_GL3_SOURCE})
target_compile_definitions(matmesh_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
# Third-party source: its own warnings are not ours to fix.
target_compile_options(matmesh_imgui_gl3 PRIVATE -w -include ${CMAKE_CURRENT_SOURCE_DIR}/render/gl.hpp)
target_include_directories(matmesh_imgui_gl3 SYSTEM PRIVATE /usr/include/imgui/backends)
target_link_libraries(matmesh_imgui_gl3 PUBLIC PkgConfig::IMGUI)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/panels/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/main_window.cpp)
add_library(matmesh_app STATIC ${APP_SOURCES})
# Where the Samples menu looks (MATMESH_ASSETS in the environment overrides it at run time).
target_compile_definitions(matmesh_app PUBLIC MATMESH_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# nlohmann's JSON for File → Export of the medial axis (io::matToJson), as `matmesh mat` writes it.
target_link_libraries(matmesh_app PUBLIC matmesh_render matmesh_imgui_gl3 CLI11::CLI11 Threads::Threads
                      nlohmann_json::nlohmann_json)

# The window's GL library must come after the static libraries that call GL on the link line: Debian's
# toolchain links with --as-needed, which drops a shared library named before its first user (issue 18:
# "undefined reference to glPixelStorei" on a bare machine). Named as the dependencies of one interface
# target, CMake orders them as in the headless binary: every static library first, then libGL.
add_library(matmesh_window INTERFACE)
target_link_libraries(matmesh_window INTERFACE matmesh_app glfw OpenGL::GL)
add_executable(matmesh-viewer app/main_window.cpp)
target_link_libraries(matmesh-viewer PRIVATE matmesh_window)

add_library(matmesh_headless STATIC headless/offscreen.cpp headless/session.cpp headless/shot.cpp)
target_link_libraries(matmesh_headless PUBLIC matmesh_app PkgConfig::OSMESA)
add_executable(matmesh-viewer-headless headless/main.cpp)
target_link_libraries(matmesh-viewer-headless PRIVATE matmesh_headless)

# Siblings in the build's top folder, beside `matmesh`: the window finds the headless binary there.
set_target_properties(matmesh-viewer matmesh-viewer-headless PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(matmesh-viewer matmesh-viewer-headless)
