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
