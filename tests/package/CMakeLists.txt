# campath as a package: install it to a fresh prefix, then configure, build and run a separate
# consumer project (tests/package/consumer) with find_package(campath CONFIG) against it. Only
# the installed headers are on the consumer's include path, so a public header that includes an
# uninstalled one fails here.
add_test(NAME "package: find_package(campath) from an installed prefix builds and runs a consumer"
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DGENERATOR=${CMAKE_GENERATOR}
          -DCXX=${CMAKE_CXX_COMPILER}
          "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties("package: find_package(campath) from an installed prefix builds and runs a consumer"
  PROPERTIES TIMEOUT 300 LABELS package)

# The layers: no file in app/model or export/ includes GL, GLFW or ImGui (nor a higher app layer).
add_test(NAME "package: app/model and export/ include no GL, GLFW, ImGui or higher-layer header"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("package: app/model and export/ include no GL, GLFW, ImGui or higher-layer header"
  PROPERTIES LABELS package)
