# campath::export: the format writers (CSV, nerfstudio camera_path.json, glTF 2.0, Nuke .chan) and
# the one exportPath they share; the importers (nerfstudio, glTF camera animations, CSV) and the
# keyframe fit they share. GUI-free and GL-free: campath, nlohmann-json and tinygltf only.
find_package(TinyGLTF REQUIRED)  # Debian's libtinygltf-dev: a shared library with a CMake package
add_library(campath_export STATIC
  src/chan_export.cpp
  src/csv_export.cpp
  src/csv_import.cpp
  src/export_path.cpp
  src/gltf_export.cpp
  src/gltf_import.cpp
  src/keyframe_fit.cpp
  src/nerfstudio_export.cpp
  src/nerfstudio_import.cpp
  src/path_import.cpp
)
add_library(campath::export ALIAS campath_export)
# PIC like campath: the Python module links both into a shared object.
set_target_properties(campath_export PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(campath_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(campath_export PUBLIC campath::campath PRIVATE TinyGLTF::TinyGLTF)
target_compile_options(campath_export PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
