# The library `matmesh` (pure: no GL, no window system) and the `matmesh` command-line tool.
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost REQUIRED)
pkg_check_modules(DIME REQUIRED IMPORTED_TARGET dime)

# One folder per stage (DESIGN.md); every .cpp in a stage folder belongs to the library.
file(GLOB MATMESH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/curves/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/shape/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/mat/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/decompose/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/mesh/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/surface/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pipeline/*.cpp)
add_library(matmesh STATIC ${MATMESH_SOURCES})
add_library(matmesh::matmesh ALIAS matmesh)
target_include_directories(matmesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(matmesh PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE pugixml::pugixml PkgConfig::DIME Boost::headers)

file(GLOB MATMESH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(matmesh-cli ${MATMESH_CLI_SOURCES})
set_target_properties(matmesh-cli PROPERTIES OUTPUT_NAME matmesh RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(matmesh-cli PRIVATE matmesh CLI11::CLI11 nlohmann_json::nlohmann_json)
