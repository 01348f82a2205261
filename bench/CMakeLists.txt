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

# The mesh benchmark (issue 20; README "The mesh benchmark", driven by mesh_bench.py): whole processes
# reading Triangle's .poly and printing one JSON line of figures, measured the same way (mesh_peer.cpp).
# The peers are GPL like CGAL; Gmsh's C++ API comes as a bare library and header (libgmsh-dev).
add_library(matmesh_bench_mesh_peer STATIC mesh_peer.cpp)
target_link_libraries(matmesh_bench_mesh_peer PUBLIC matmesh CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(matmesh-bench-mesh-input mesh_input.cpp inputs.cpp)
add_executable(matmesh-bench-ours-mesh ours_mesh.cpp)
add_executable(matmesh-bench-cgal-mesh cgal_mesh.cpp)
target_link_libraries(matmesh-bench-cgal-mesh PRIVATE CGAL::CGAL)
set(MATMESH_MESH_BENCH_TARGETS matmesh-bench-mesh-input matmesh-bench-ours-mesh matmesh-bench-cgal-mesh)

find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
if(GMSH_INCLUDE_DIR AND GMSH_LIBRARY)
  add_executable(matmesh-bench-gmsh-mesh gmsh_mesh.cpp)
  target_include_directories(matmesh-bench-gmsh-mesh PRIVATE ${GMSH_INCLUDE_DIR})
  target_link_libraries(matmesh-bench-gmsh-mesh PRIVATE ${GMSH_LIBRARY})
  list(APPEND MATMESH_MESH_BENCH_TARGETS matmesh-bench-gmsh-mesh)
else()
  message(STATUS "Gmsh's C++ API not found (libgmsh-dev): matmesh-bench-gmsh-mesh is not built")
endif()
foreach(t ${MATMESH_MESH_BENCH_TARGETS})
  target_link_libraries(${t} PRIVATE matmesh_bench_mesh_peer)
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
