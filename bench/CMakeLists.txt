# Benchmarks against peers (DESIGN.md: speed as a ratio to the best peer on the same input). CGAL is
# GPL: it is linked into these executables only, never into the library or the tools.
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(matmesh-bench-mat mat_bench.cpp inputs.cpp isolate.cpp boost_voronoi.cpp cgal_sdg.cpp)
target_link_libraries(matmesh-bench-mat PRIVATE matmesh CGAL::CGAL Boost::headers CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(matmesh-bench-mat PRIVATE
  MATMESH_BENCH_RESULTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/results")
set_target_properties(matmesh-bench-mat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The viewer's frame rates and threshold-angle latency on OSMesa (no X server), through the viewer's own
# headless session: built only with the viewer. It links OSMesa and never libGL (TOOLCHAIN.md).
if(TARGET matmesh_headless)
  add_executable(matmesh-bench-viewer viewer_bench.cpp)
  target_link_libraries(matmesh-bench-viewer PRIVATE matmesh_headless CLI11::CLI11)
  target_compile_definitions(matmesh-bench-viewer PRIVATE
    MATMESH_BENCH_RESULTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/results"
    MATMESH_GLYPH_DIR="${PROJECT_SOURCE_DIR}/tests/data/svg")
  set_target_properties(matmesh-bench-viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
