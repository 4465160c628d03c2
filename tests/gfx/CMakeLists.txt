# The splat renderer (app/gfx/splat_*): sorting, the 3DGS reader fields, and the GL output against an
# independent CPU rasterizer (GL cases under tests/support/with_xvfb.sh).
add_library(splat_test_support STATIC splat_reference.cpp splat_scenes.cpp)
target_link_libraries(splat_test_support PUBLIC campath::campath)
target_include_directories(splat_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(splat_test_support PRIVATE -Wall -Wextra)

add_executable(splat_tests splat_tests.cpp splat_detail_tests.cpp)
target_link_libraries(splat_tests PRIVATE editor_gfx editor_scene splat_test_support glfw stb::stb doctest::doctest)
target_compile_options(splat_tests PRIVATE -Wall -Wextra)
find_program(XVFB_FOR_SPLATS Xvfb)
if(XVFB_FOR_SPLATS)
  add_test(NAME "gfx: splat renderer, sorter and 3DGS fields (GL under Xvfb)"
    COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh $<TARGET_FILE:splat_tests>)
  set_tests_properties("gfx: splat renderer, sorter and 3DGS fields (GL under Xvfb)" PROPERTIES TIMEOUT 300 LABELS gfx)
else()
  add_skipped_test("gfx: splat renderer, sorter and 3DGS fields (GL under Xvfb)" "Xvfb not found (apt-get install xvfb)")
endif()

# splat_bench: frame and sort times of N synthetic splats at WxH while the camera flies, the
# load and draw of a large file, and PNGs of a scene as points and as splats (see --help).
add_executable(splat_bench splat_bench.cpp)
target_link_libraries(splat_bench PRIVATE editor_gfx editor_scene splat_test_support glfw stb::stb)
target_compile_options(splat_bench PRIVATE -Wall -Wextra)
if(XVFB_FOR_SPLATS)
  # A smoke run (it must start, draw and print its figures); the real figures come from the README's command.
  add_test(NAME "gfx: splat_bench smoke run (5,000 splats, 3 frames)"
    COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh $<TARGET_FILE:splat_bench> --splats 5000 --size 320x180 --frames 3)
  set_tests_properties("gfx: splat_bench smoke run (5,000 splats, 3 frames)" PROPERTIES TIMEOUT 300 LABELS "gfx;bench"
    PASS_REGULAR_EXPRESSION "5000 splats at 320x180, 3 frames flying")
endif()

# The path overlay's GPU geometry (app/gfx/path_geometry): vertex-shader samples, glyphs and look-at
# lines read back by transform feedback against the CPU curve and glyphs; incremental key uploads.
add_executable(path_geometry_tests path_geometry_tests.cpp)
target_link_libraries(path_geometry_tests PRIVATE editor_gfx glfw doctest::doctest)
target_compile_options(path_geometry_tests PRIVATE -Wall -Wextra)
if(XVFB_FOR_SPLATS)
  add_test(NAME "gfx: path overlay geometry on the GPU (GL under Xvfb)"
    COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh $<TARGET_FILE:path_geometry_tests>)
  set_tests_properties("gfx: path overlay geometry on the GPU (GL under Xvfb)" PROPERTIES TIMEOUT 300 LABELS gfx)
else()
  add_skipped_test("gfx: path overlay geometry on the GPU (GL under Xvfb)" "Xvfb not found (apt-get install xvfb)")
endif()
