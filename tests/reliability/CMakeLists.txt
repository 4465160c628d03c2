# Reliability properties of the editor's GUI-free model (issue 6).
add_executable(reliability_tests undo_property_tests.cpp)
target_link_libraries(reliability_tests PRIVATE camera_editor_model doctest::doctest)
target_include_directories(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/tests/unit)
doctest_discover_tests(reliability_tests TEST_PREFIX "reliability: ")
