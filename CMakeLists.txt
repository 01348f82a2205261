cmake_minimum_required(VERSION 3.22)
project(matmesh VERSION 0.1.0 LANGUAGES CXX)

option(MATMESH_VIEWER "Build matmesh-viewer (needs GLFW, Dear ImGui, OSMesa)" ON)
option(MATMESH_TESTS "Build the doctest tests" ON)
option(MATMESH_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(MATMESH_BENCH "Build the benchmarks against peers (needs CGAL, Gmsh; GPL, bench/ only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports -Wmaybe-uninitialized falsely when std::variant<…, with-vector…> is moved at -O2
# (GCC bug 105562 and relatives); the warning is noise for the Element variant.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
endif()

if(MATMESH_FUZZ)
  # Instrument everything for coverage and memory errors; the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)

add_subdirectory(core)
if(MATMESH_VIEWER)
  add_subdirectory(viewer)
endif()
if(MATMESH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MATMESH_BENCH)
  add_subdirectory(bench)
endif()
