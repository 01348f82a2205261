find_package(doctest REQUIRED)
include(doctest)
find_package(nlohmann_json 3 REQUIRED)

# Core tests: every tests/core/*.cpp is part of one doctest binary; data files are read from the source
# tree through MATMESH_TEST_DATA.
file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(matmesh-tests ${CORE_TEST_SOURCES})
target_link_libraries(matmesh-tests PRIVATE matmesh doctest::doctest nlohmann_json::nlohmann_json)
target_compile_definitions(matmesh-tests PRIVATE
  MATMESH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MATMESH_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  MATMESH_CLI="$<TARGET_FILE:matmesh-cli>")
add_dependencies(matmesh-tests matmesh-cli)
doctest_discover_tests(matmesh-tests)

# Fuzz targets: tests/fuzz/fuzz_<reader>.cpp each define LLVMFuzzerTestOneInput. With MATMESH_FUZZ and
# clang they become libFuzzer binaries; always, they are linked with a replay driver that runs the
# saved corpus (tests/fuzz/corpus/<reader>/) as part of the normal test run.
file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.cpp)
foreach(src ${FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "fuzz_" "" reader ${name})
  add_executable(replay_${reader} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_link_libraries(replay_${reader} PRIVATE matmesh)
  add_test(NAME fuzz-replay-${reader}
           COMMAND replay_${reader} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${reader})
  if(MATMESH_FUZZ)
    add_executable(${name} ${src})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE matmesh)
  endif()
endforeach()

if(MATMESH_VIEWER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/CMakeLists.txt)
  add_subdirectory(viewer)
endif()
