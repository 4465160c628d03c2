# The Python module `campath` (pybind11) over campath::campath and campath::export. It lands in
# ${CMAKE_BINARY_DIR}/python, so `PYTHONPATH=build/python python3 -c "import campath"` works
# without installing; `cmake --install` puts it and its type stubs (campath.pyi) into the
# interpreter's site-packages layout under the install prefix (CAMERA_EDITOR_PYTHON_INSTALL_DIR).
pybind11_add_module(campath_python MODULE
  src/module.cpp
  src/baked_path.cpp
  src/diagnostic_error.cpp
  src/keyframe_binding.cpp
  src/settings_binding.cpp
  src/document_binding.cpp
  src/path_binding.cpp
  src/export_binding.cpp
)
set_target_properties(campath_python PROPERTIES
  OUTPUT_NAME campath
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(campath_python PRIVATE campath::campath campath::export)
target_compile_options(campath_python PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
target_compile_definitions(campath_python PRIVATE CAMPATH_PYTHON_VERSION="${PROJECT_VERSION}")
# The stubs next to the module in the build tree too, so editors complete against build/python.
configure_file(campath.pyi ${CMAKE_BINARY_DIR}/python/campath.pyi COPYONLY)

# Python3_SITEARCH (e.g. /usr/local/lib/python3.11/dist-packages) relative to the interpreter's
# prefix when it lies under it, so the layout follows CMAKE_INSTALL_PREFIX.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.prefix)"
                OUTPUT_VARIABLE _campath_python_prefix OUTPUT_STRIP_TRAILING_WHITESPACE)
file(RELATIVE_PATH _campath_site_rel "${_campath_python_prefix}" "${Python3_SITEARCH}")
if(_campath_site_rel MATCHES "^\\.\\.")
  set(_campath_site_rel "${Python3_SITEARCH}")
endif()
set(CAMERA_EDITOR_PYTHON_INSTALL_DIR "${_campath_site_rel}" CACHE STRING
    "Where cmake --install puts the Python module, relative to CMAKE_INSTALL_PREFIX (or absolute)")
install(TARGETS campath_python LIBRARY DESTINATION ${CAMERA_EDITOR_PYTHON_INSTALL_DIR})
install(FILES campath.pyi DESTINATION ${CAMERA_EDITOR_PYTHON_INSTALL_DIR})
