add_executable(core_tests
  main.cpp
  test_arc_length.cpp
  test_arc_length_pool.cpp
  test_camera_frame.cpp
  test_camera_path.cpp
  test_crash_safe_save.cpp
  test_end_tangents.cpp
  test_fast_json.cpp
  test_hostile_input.cpp
  test_huge_pages.cpp
  test_keyframe_list.cpp
  test_parallel_for.cpp
  test_scene_file.cpp
  test_segment_time_index.cpp
  test_sin_cos.cpp
  test_speed_ramp.cpp
  test_timing.cpp
  test_timing_reference.cpp
  test_view_direction.cpp
  test_look_at_view.cpp
)
target_link_libraries(core_tests PRIVATE campath::campath doctest::doctest)
target_compile_options(core_tests PRIVATE -Wall -Wextra)
doctest_discover_tests(core_tests ADD_LABELS 1)
