# The CLI tested through the real binary, as a script or a person would call it.
add_executable(cli_tests cli_tests.cpp cli_hostile_tests.cpp)
target_link_libraries(cli_tests PRIVATE campath::campath doctest::doctest test_support)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_compile_definitions(cli_tests PRIVATE
  CAMERA_EDITOR_BINARY="$<TARGET_FILE:camera-editor>"
  CAMERA_EDITOR_ASSETS="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(cli_tests camera-editor)
doctest_discover_tests(cli_tests TEST_PREFIX "cli: ")
