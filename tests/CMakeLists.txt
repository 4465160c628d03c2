option(CAMERA_EDITOR_FUZZ "Build only the libFuzzer targets (needs clang and fuzzer sanitizer flags)" OFF)
if(CAMERA_EDITOR_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# A test that cannot run here (a tool is missing) still shows up: it prints why and is reported
# as skipped by ctest (exit code 77), instead of silently not existing.
# Header-only helpers the tests share (tests/support/run_program.h: run the real binary).
add_library(test_support INTERFACE)
target_include_directories(test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

function(add_skipped_test name reason)
  add_test(NAME "${name}" COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${reason}")
  set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endfunction()

find_package(doctest REQUIRED)
include(doctest)

add_subdirectory(core)
add_subdirectory(package)
if(TARGET campath_python)
  add_subdirectory(python)
else()
  add_skipped_test("python: module tests"
                   "the Python module was not built (off, or no python3-dev / python3-numpy / pybind11-dev found)")
endif()
if(CAMERA_EDITOR_BUILD_APP)
  add_subdirectory(cli)
  add_subdirectory(export)
  add_subdirectory(gfx)
  add_subdirectory(model)
  add_subdirectory(scene)
  add_subdirectory(ui)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
    add_subdirectory(render)
  endif()
endif()
if(CAMERA_EDITOR_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
