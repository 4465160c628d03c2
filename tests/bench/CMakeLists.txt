# Benchmarks of the core (issue 2, "Speed of the core") and the table-vs-accurate accuracy check.
# Figures: build Release, then
#   core_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#   core_accuracy
find_package(benchmark REQUIRED)

add_library(campath_bench_support STATIC bench_support.cpp)
target_link_libraries(campath_bench_support PUBLIC campath::campath)
target_compile_options(campath_bench_support PRIVATE -Wall -Wextra)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE campath_bench_support benchmark::benchmark)

add_executable(core_accuracy core_accuracy.cpp)
target_link_libraries(core_accuracy PRIVATE campath_bench_support)

# CTest: prove the benchmarks run (a very short run, no timing assertions: speed targets are
# benchmarks, not timed tests) and check accuracy, which is not timing and may fail.
add_test(NAME bench.core_bench.smoke
         COMMAND core_bench --benchmark_min_time=0.001)
add_test(NAME bench.core_accuracy COMMAND core_accuracy)
set_tests_properties(bench.core_bench.smoke bench.core_accuracy PROPERTIES LABELS bench TIMEOUT 300)

# Arc length and motion quality report (issue 5): every arc-length method swept over its sample
# count or tolerance, next to Boost.Math (header-only: libboost-dev), on the demo, a spiral, a
# cusp path and 1,000 random keys. Full run (docs/arc-length.md):
#   arc_length_report --csv arc-length.csv --view-csv arc-length-view.csv
# (docs/plot-arc-length.gp plots the CSV).
# CTest runs a quick sweep; it asserts accuracy orderings (never timing).
find_package(Boost 1.71 REQUIRED)
add_executable(arc_length_report arc_length_report.cpp)
target_link_libraries(arc_length_report PRIVATE campath_bench_support Boost::headers)
target_compile_definitions(arc_length_report PRIVATE CAMPATH_DEMO_FILE="${PROJECT_SOURCE_DIR}/assets/demo.json")
target_compile_options(arc_length_report PRIVATE -Wall -Wextra)
add_test(NAME bench.arc_length_report.quick
         COMMAND arc_length_report --quick --csv ${CMAKE_CURRENT_BINARY_DIR}/arc-length-quick.csv
                 --view-csv ${CMAKE_CURRENT_BINARY_DIR}/arc-length-view-quick.csv)
set_tests_properties(bench.arc_length_report.quick PROPERTIES LABELS bench TIMEOUT 300)

# The C++ side of the Python module's speed check (python_sample_bench.py, issue 20).
add_executable(sample_timing sample_timing.cpp)
target_link_libraries(sample_timing PRIVATE campath::campath)

# The PNG encoder of `render` alone (issue 19): app::PngEncoder at each level and filter against
# stb_image_write, on a 1280x720 frame. Full run:
#   png_encoder_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
if(TARGET editor_render)
  add_executable(png_encoder_bench png_encoder_bench.cpp)
  target_link_libraries(png_encoder_bench PRIVATE editor_render stb::stb benchmark::benchmark)
  target_compile_definitions(png_encoder_bench PRIVATE PNG_BENCH_FRAME="${CMAKE_CURRENT_SOURCE_DIR}/demo_frame_1280x720.png")
  target_compile_options(png_encoder_bench PRIVATE -Wall -Wextra)
  add_test(NAME bench.png_encoder_bench.smoke COMMAND png_encoder_bench --benchmark_min_time=0.001
           --benchmark_filter=BM_PngEncoder/1/2|BM_StbImageWrite)
  set_tests_properties(bench.png_encoder_bench.smoke PROPERTIES LABELS bench TIMEOUT 300)
endif()

# Opening a large scene (issue 19, target 2): load and bake time and the heap bytes per key, counted
# by the program's own operator new. Full run:
#   build/tests/ui/make_scene 100000 /tmp/k100k.json && load_bench /tmp/k100k.json --repeat 3
add_executable(load_bench load_bench.cpp)
target_link_libraries(load_bench PRIVATE campath::campath)
target_compile_options(load_bench PRIVATE -Wall -Wextra)
add_test(NAME bench.load_bench.smoke COMMAND load_bench ${PROJECT_SOURCE_DIR}/assets/demo.json)
set_tests_properties(bench.load_bench.smoke PROPERTIES LABELS bench TIMEOUT 300)
