# camera_core: the pure mathematics of camera paths. GLM and nlohmann-json only: never GL, GLFW or ImGui.
add_library(camera_core STATIC
  src/arc_length_table.cpp
  src/camera_frame.cpp
  src/camera_path.cpp
  src/csv_export.cpp
  src/diagnostic.cpp
  src/frame_track.cpp
  src/document_validation.cpp
  src/frame_sampling.cpp
  src/hermite_segment.cpp
  src/keyframe_list.cpp
  src/nerfstudio_export.cpp
  src/path_settings.cpp
  src/scene_file.cpp
  src/segment_time_index.cpp
  src/speed_ramp.cpp
  src/tangents.cpp
  src/view_direction.cpp
)
target_include_directories(camera_core PUBLIC include)
target_link_libraries(camera_core PUBLIC glm::glm nlohmann_json::nlohmann_json)
target_compile_options(camera_core PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# The core never reads errno: without this, every sqrt carries a branch to the library call and
# the quadrature loops (HermiteSegment::speeds) cannot be vectorized.
target_compile_options(camera_core PRIVATE -fno-math-errno)
add_library(camera::core ALIAS camera_core)
