# libFuzzer target; only in a build configured with clang and CAMERA_EDITOR_FUZZ=ON, e.g.
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCAMERA_EDITOR_FUZZ=ON \
#     -DCAMERA_EDITOR_BUILD_APP=OFF -DCAMERA_EDITOR_BUILD_BENCHMARKS=OFF \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
# Only the fuzz target's link adds -fsanitize=fuzzer (instrumenting core alone fails to link).
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE campath::campath)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)

set(CAMERA_EDITOR_FUZZ_SECONDS 60 CACHE STRING "How long the CTest fuzz run lasts (seconds)")
# New inputs go to a scratch corpus in the build folder; the seed corpus in git stays as it is.
add_test(NAME fuzz_scene_bounded
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
          $<TARGET_FILE:fuzz_scene> -max_total_time=${CAMERA_EDITOR_FUZZ_SECONDS} -rss_limit_mb=2048
          -max_len=65536 -timeout=10 -print_final_stats=1 -dict=${CMAKE_CURRENT_SOURCE_DIR}/scene.dict
          ${CMAKE_CURRENT_BINARY_DIR}/corpus-work ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz_scene_bounded PROPERTIES TIMEOUT 600 LABELS fuzz)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus-work)
