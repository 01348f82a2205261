# Viewer tests; all run in the normal test run without an X server.
#   matmesh-viewer-scene-tests   the GL-free scene: what is drawn, picking, camera, the draw mode
#   matmesh-viewer-golden-tests  golden images and pixel assertions of every stage, rendered in process
#                                with OSMesa, the medial axis worker thread, and the stages of a viewer
#                                driven frame by frame (a new threshold angle, an engine error).
#                                Regenerate the goldens on purpose with
#                                  MATMESH_UPDATE_GOLDENS=1 ctest --test-dir build -R golden
#   viewer-window-smoke          the real GLFW window under Xvfb (skipped when xvfb-run is missing)
#   viewer-no-display, viewer-headless-*  the command line's contracts
#   viewer-export-equals-cli-*   --export-mesh (File > Export) byte-identical to `matmesh mesh`
file(GLOB SCENE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene_*.cpp)
add_executable(matmesh-viewer-scene-tests ${SCENE_TEST_SOURCES})
target_link_libraries(matmesh-viewer-scene-tests PRIVATE matmesh_scene doctest::doctest)
doctest_discover_tests(matmesh-viewer-scene-tests TEST_PREFIX "viewer-scene/")

add_library(matmesh_image_compare STATIC image_compare.cpp)
target_include_directories(matmesh_image_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(matmesh_image_compare PUBLIC matmesh_render)

# OSMesa only, never libGL (TOOLCHAIN.md): matmesh_headless brings libOSMesa.
add_executable(matmesh-viewer-golden-tests golden_test.cpp stage_golden_test.cpp mat_stage_test.cpp
  mesh_stage_test.cpp worker_test.cpp export_test.cpp scene_main.cpp)
target_link_libraries(matmesh-viewer-golden-tests PRIVATE
  matmesh_headless matmesh_image_compare doctest::doctest)
target_compile_definitions(matmesh-viewer-golden-tests PRIVATE
  MATMESH_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  MATMESH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  MATMESH_GOLDEN_OUT="${CMAKE_CURRENT_BINARY_DIR}/golden-out")
# llvmpipe on every host, so a machine with a GPU renders what the goldens were made with.
doctest_discover_tests(matmesh-viewer-golden-tests TEST_PREFIX "viewer-golden/"
                       PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=llvmpipe")

add_executable(matmesh-viewer-image-diff image_diff_main.cpp)
target_link_libraries(matmesh-viewer-image-diff PRIVATE matmesh_image_compare)

set(SAMPLE ${PROJECT_SOURCE_DIR}/assets/plate.json)
add_test(NAME viewer-window-smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window_smoke.sh $<TARGET_FILE:matmesh-viewer>
                 $<TARGET_FILE:matmesh-viewer-image-diff> ${SAMPLE} ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(viewer-window-smoke PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "GALLIUM_DRIVER=llvmpipe"
                     TIMEOUT 120)

add_test(NAME viewer-no-display
         COMMAND env -u DISPLAY -u WAYLAND_DISPLAY $<TARGET_FILE:matmesh-viewer> ${SAMPLE})
set_tests_properties(viewer-no-display PROPERTIES PASS_REGULAR_EXPRESSION "no window system.*--headless")

# --headless through the window binary's hand-over to matmesh-viewer-headless.
add_test(NAME viewer-headless-screenshot
         COMMAND env -u DISPLAY $<TARGET_FILE:matmesh-viewer> --headless --size 640x400
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/headless-plate.png ${SAMPLE})
set_tests_properties(viewer-headless-screenshot PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=llvmpipe")
# The stages by name, with an offset distance; an unknown stage is bad usage (exit 2).
foreach(stage shape offsets mat regions subdomains mesh)
  add_test(NAME viewer-headless-stage-${stage}
           COMMAND sh -c "rm -f \"$1\"; \"$0\" --headless --size 320x200 --stage $2 --offset 0.5 --screenshot \"$1\" \"$3\" && [ -s \"$1\" ]"
                   $<TARGET_FILE:matmesh-viewer> ${CMAKE_CURRENT_BINARY_DIR}/headless-${stage}.png ${stage} ${SAMPLE})
  set_tests_properties(viewer-headless-stage-${stage} PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=llvmpipe")
endforeach()
add_test(NAME viewer-headless-bad-stage
         COMMAND sh -c "\"$0\" --headless --stage strips --screenshot never.png \"$1\" 2>&1; echo exit=$?"
                 $<TARGET_FILE:matmesh-viewer> ${SAMPLE})
set_tests_properties(viewer-headless-bad-stage PROPERTIES PASS_REGULAR_EXPRESSION "--stage.*\nexit=2")
# File > Export as the command line writes it: the same options give the same bytes, fine and coarse.
foreach(ext msh vtu svg)
  add_test(NAME viewer-export-equals-cli-${ext}
           COMMAND sh -c "set -e; o='--threshold-angle 160 --max-aspect 4 --short-branch 0.3 --size 0.4 --max-size 3 --smooth 2 --refine-near 1 --refine-near 0:2 --refine-factor 0.5'; rm -f \"$3\".viewer.$4 \"$3\".cli.$4; \"$0\" --headless $o --export-mesh \"$3\".viewer.$4 \"$2\"; \"$1\" mesh \"$2\" -o \"$3\".cli.$4 $o; cmp \"$3\".viewer.$4 \"$3\".cli.$4"
                   $<TARGET_FILE:matmesh-viewer> $<TARGET_FILE:matmesh-cli> ${PROJECT_SOURCE_DIR}/assets/cam.json
                   ${CMAKE_CURRENT_BINARY_DIR}/export-cam ${ext})
  set_tests_properties(viewer-export-equals-cli-${ext} PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=llvmpipe")
endforeach()
add_test(NAME viewer-export-equals-cli-coarse
         COMMAND sh -c "set -e; rm -f \"$3\".viewer.msh \"$3\".cli.msh; \"$0\" --headless --coarse --msh-version 2.2 --export-mesh \"$3\".viewer.msh \"$2\"; \"$1\" mesh \"$2\" -o \"$3\".cli.msh --coarse --msh-version 2.2; cmp \"$3\".viewer.msh \"$3\".cli.msh"
                 $<TARGET_FILE:matmesh-viewer> $<TARGET_FILE:matmesh-cli> ${SAMPLE} ${CMAKE_CURRENT_BINARY_DIR}/export-plate-coarse)
set_tests_properties(viewer-export-equals-cli-coarse PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=llvmpipe")
# A file that does not load: exit code 1 and the reader's one-line error, no picture written.
add_test(NAME viewer-headless-bad-input
         COMMAND sh -c "rm -f \"$1\"; \"$0\" --headless --screenshot \"$1\" \"$2\" 2>&1; echo exit=$?; [ ! -e \"$1\" ] || echo written"
                 $<TARGET_FILE:matmesh-viewer> ${CMAKE_CURRENT_BINARY_DIR}/never.png
                 ${CMAKE_CURRENT_SOURCE_DIR}/missing.json)
set_tests_properties(viewer-headless-bad-input PROPERTIES
  PASS_REGULAR_EXPRESSION "error: [^\n]*missing.json: cannot open[^\n]*\nexit=1" FAIL_REGULAR_EXPRESSION "written"
  ENVIRONMENT "GALLIUM_DRIVER=llvmpipe")
