# The Python module's tests: pytest (Debian's python3-pytest) over build/python. When the app is
# built, CAMERA_EDITOR_CLI names camera-editor, and the tests compare with `info` and `sample`.
set(_campath_python_env PYTHONPATH=${CMAKE_BINARY_DIR}/python CAMPATH_BUILD_DIR=${CMAKE_BINARY_DIR}
    CAMPATH_SITE_DIR=${CAMERA_EDITOR_PYTHON_INSTALL_DIR} CMAKE=${CMAKE_COMMAND})
if(TARGET camera-editor)
  list(APPEND _campath_python_env CAMERA_EDITOR_CLI=$<TARGET_FILE:camera-editor>)
endif()
foreach(part document errors path cli readme stubs install)
  add_test(NAME "python: ${part}"
           COMMAND ${CMAKE_COMMAND} -E env ${_campath_python_env}
                   ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${part}.py)
endforeach()
if(NOT TARGET camera-editor)
  # Without the app every test of test_cli.py is skipped (pytest prints the reason): say so.
  set_tests_properties("python: cli" PROPERTIES SKIP_REGULAR_EXPRESSION "[0-9]+ skipped")
endif()
