# The scene loader (app/scene): every format and every bad input, with files the tests write.
add_library(scene_test_files STATIC model_files.cpp)
# campath brings GLM and nlohmann-json.
target_link_libraries(scene_test_files PUBLIC campath::campath PRIVATE stb::stb)

add_executable(scene_tests scene_tests.cpp)
target_link_libraries(scene_tests PRIVATE editor_scene scene_test_files doctest::doctest)
target_compile_options(scene_tests PRIVATE -Wall -Wextra)
doctest_discover_tests(scene_tests TEST_PREFIX "scene: ")

# make_big_scene DIR: a 1,000,000-triangle .glb and a 3,000,000-point splat PLY for the load benchmark.
add_executable(make_big_scene make_big_scene.cpp)
target_link_libraries(make_big_scene PRIVATE scene_test_files)

# scene_load_bench FILE...: load each file (as the editor would) and print the time.
add_executable(scene_load_bench scene_load_bench.cpp)
target_link_libraries(scene_load_bench PRIVATE editor_scene)

# camera-editor scene-info, through the real binary as a script would call it.
add_executable(scene_cli_tests scene_cli_tests.cpp)
target_link_libraries(scene_cli_tests PRIVATE scene_test_files doctest::doctest test_support)
target_compile_definitions(scene_cli_tests PRIVATE CAMERA_EDITOR_BINARY="$<TARGET_FILE:camera-editor>")
add_dependencies(scene_cli_tests camera-editor)
doctest_discover_tests(scene_cli_tests TEST_PREFIX "scene cli: ")

# The document's "scene" field (campath only).
add_executable(scene_document_tests scene_document_tests.cpp)
target_link_libraries(scene_document_tests PRIVATE campath::campath doctest::doctest)
target_compile_options(scene_document_tests PRIVATE -Wall -Wextra)
doctest_discover_tests(scene_document_tests TEST_PREFIX "scene document: ")

# The user's scene drawn: --screenshot and `render` of documents naming a generated red cube, a green
# point cloud, a missing file and a +Z-up placement, checked by the colour of their pixels.
add_executable(scene_view_tool scene_view_tool.cpp)
target_link_libraries(scene_view_tool PRIVATE scene_test_files stb::stb)
target_compile_options(scene_view_tool PRIVATE -Wall -Wextra)
find_program(SCENE_XVFB Xvfb)
if(SCENE_XVFB)
  add_test(NAME "scene: the user's scene in --screenshot and render (pixels)"
    COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh ${CMAKE_CURRENT_SOURCE_DIR}/scene_view_test.sh
            $<TARGET_FILE:camera-editor> $<TARGET_FILE:scene_view_tool> ${CMAKE_CURRENT_BINARY_DIR}/view)
  set_tests_properties("scene: the user's scene in --screenshot and render (pixels)" PROPERTIES TIMEOUT 300 LABELS render RUN_SERIAL TRUE)
endif()

# The user's scene in the editor's model: ray cast, placed bounds, the background loader, the
# undoable scene edits (no GL).
add_executable(scene_state_tests scene_state_tests.cpp)
target_link_libraries(scene_state_tests PRIVATE editor_model scene_test_files doctest::doctest)
target_compile_options(scene_state_tests PRIVATE -Wall -Wextra)
doctest_discover_tests(scene_state_tests TEST_PREFIX "scene state: ")
find_program(SCENE_XDOTOOL xdotool)
if(SCENE_XVFB AND SCENE_XDOTOOL)
  add_test(NAME "scene: Scene > Open scene..., save, undo (xdotool)"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_open_test.sh $<TARGET_FILE:camera-editor> $<TARGET_FILE:scene_view_tool>)
  set_tests_properties("scene: Scene > Open scene..., save, undo (xdotool)" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
endif()

# The simplified version drawn while the camera moves (meshoptimizer, the point subset).
add_executable(scene_lod_tests scene_lod_tests.cpp)
target_link_libraries(scene_lod_tests PRIVATE editor_scene doctest::doctest)
target_compile_options(scene_lod_tests PRIVATE -Wall -Wextra)
doctest_discover_tests(scene_lod_tests TEST_PREFIX "scene lod: ")
