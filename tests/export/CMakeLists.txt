# Export (glTF, nerfstudio, CSV) through the real binary, read back with independent readers
# (tinygltf's loader, nlohmann json, a CSV parser), and the glTF checked by the Khronos validator.
find_package(TinyGLTF REQUIRED)  # the independent glTF reader of the tests
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE)
  set(NODE_EXECUTABLE "")
endif()
set(VALIDATOR_DIR ${PROJECT_SOURCE_DIR}/tests/validator)

function(export_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE campath::export doctest::doctest TinyGLTF::TinyGLTF test_support)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE
    CAMERA_EDITOR_BINARY="$<TARGET_FILE:camera-editor>"
    CAMERA_EDITOR_ASSETS="${PROJECT_SOURCE_DIR}/assets"
    NODE_EXECUTABLE="${NODE_EXECUTABLE}"
    GLTF_VALIDATE_SCRIPT="${VALIDATOR_DIR}/validate.js")
  add_dependencies(${name} camera-editor)
endfunction()

export_test_executable(export_tests export_tests.cpp frame_sampling_tests.cpp)
doctest_discover_tests(export_tests TEST_PREFIX "export: ")
export_test_executable(import_tests import_tests.cpp)
doctest_discover_tests(import_tests TEST_PREFIX "import: ")

# The validator: the npm package gltf-validator, installed into tests/validator/node_modules
# (git-ignored) once per ctest run by a fixture that only the validator test requires.
export_test_executable(export_validator_tests validator_tests.cpp)
add_test(NAME "export: install gltf-validator" COMMAND bash ${VALIDATOR_DIR}/setup.sh)
set_tests_properties("export: install gltf-validator" PROPERTIES FIXTURES_SETUP gltf_validator TIMEOUT 300)
doctest_discover_tests(export_validator_tests TEST_PREFIX "export: " PROPERTIES FIXTURES_REQUIRED gltf_validator)
