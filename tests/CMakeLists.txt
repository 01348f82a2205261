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

# Consumer test: the mesh writers' files read back by readers that share no code with them (meshio,
# gmsh's Python API, a parser of Triangle's format); read_mesh.py runs matmesh-write-meshes into the
# build tree first. The interpreter must import meshio and gmsh (Debian's python3-meshio and
# python3-gmsh): of python3 on PATH and Debian's own, the first that does is used, so that a pyenv or venv
# ahead on PATH without them does not hide Debian's; -DMATMESH_CONSUMER_PYTHON=… chooses another.
add_executable(matmesh-write-meshes ${CMAKE_CURRENT_SOURCE_DIR}/consumer/write_meshes.cpp)
target_link_libraries(matmesh-write-meshes PRIVATE matmesh nlohmann_json::nlohmann_json)
add_dependencies(matmesh-tests matmesh-write-meshes)
if(NOT MATMESH_CONSUMER_PYTHON)
  find_program(MATMESH_PATH_PYTHON python3)
  foreach(python ${MATMESH_PATH_PYTHON} /usr/bin/python3)
    if(NOT MATMESH_CONSUMER_PYTHON AND EXISTS ${python})
      execute_process(COMMAND ${python} -c "import meshio, gmsh"
                      RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
      if(NOT failed)
        set(MATMESH_CONSUMER_PYTHON ${python})
      endif()
    endif()
  endforeach()
endif()
if(NOT MATMESH_CONSUMER_PYTHON)
  # Registered all the same: without the readers the test fails instead of passing unseen.
  message(WARNING "No python3 imports meshio and gmsh (scripts/install-deps.sh installs them): "
                  "the test mesh-consumer-readers will fail")
  set(MATMESH_CONSUMER_PYTHON python3)
endif()
add_test(NAME mesh-consumer-readers
         COMMAND ${MATMESH_CONSUMER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/consumer/read_mesh.py
                 $<TARGET_FILE:matmesh-write-meshes> ${CMAKE_CURRENT_BINARY_DIR}/consumer-meshes)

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
