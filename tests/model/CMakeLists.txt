# The editor's GUI-free model (app/model): unit tests and the reliability properties (undo, recovery).
add_executable(editor_model_tests editor_model_tests.cpp recovery_tests.cpp hostile_model_tests.cpp curves_tests.cpp
  selection_tests.cpp screen_density_tests.cpp orbit_tests.cpp selection_edits_tests.cpp timeline_view_tests.cpp
  transform_tests.cpp point_pick_tests.cpp frame_index_tests.cpp loaded_document_tests.cpp)
target_link_libraries(editor_model_tests PRIVATE editor_model doctest::doctest)
target_include_directories(editor_model_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_compile_options(editor_model_tests PRIVATE -Wall -Wextra)
doctest_discover_tests(editor_model_tests TEST_PREFIX "model: ")

add_executable(reliability_tests undo_property_tests.cpp)
target_link_libraries(reliability_tests PRIVATE editor_model doctest::doctest)
target_include_directories(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
doctest_discover_tests(reliability_tests TEST_PREFIX "reliability: ")

# Issue 14's first-use items on the model; links the CLI to compare its verdict with the editor's.
add_executable(first_use_tests first_use_tests.cpp)
target_link_libraries(first_use_tests PRIVATE editor_model editor_cli doctest::doctest)
target_compile_options(first_use_tests PRIVATE -Wall -Wextra)
doctest_discover_tests(first_use_tests TEST_PREFIX "model: ")

# The viewport's detail while moving, clip planes and ground from the scene's size (GUI-free).
add_executable(view_detail_tests view_detail_tests.cpp)
target_link_libraries(view_detail_tests PRIVATE editor_model doctest::doctest)
target_compile_options(view_detail_tests PRIVATE -Wall -Wextra)
doctest_discover_tests(view_detail_tests TEST_PREFIX "model: ")
