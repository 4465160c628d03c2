# campath: the pure mathematics of camera paths and the scene file. GLM and nlohmann-json only:
# never GL, GLFW or ImGui. A CMake package of its own: another project can
#   add_subdirectory(path/to/core)            or, after `cmake --install`,
#   find_package(campath CONFIG REQUIRED)
# and link campath::campath. Public headers: include/campath/*.h; include/campath/detail/ holds
# the baked tables CameraPath stores by value (installed because CameraPath's layout needs them,
# not an API of their own).
cmake_minimum_required(VERSION 3.22)
project(campath VERSION 0.1.0 LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The bake splits its segments over a few threads (detail/parallel_for.h).
find_package(Threads REQUIRED)

add_library(campath STATIC
  src/arc_length_pool.cpp
  src/arc_length_table.cpp
  src/atomic_file.cpp
  src/bake_budget.cpp
  src/camera_frame.cpp
  src/camera_path.cpp
  src/diagnostic.cpp
  src/frame_track.cpp
  src/document_check.cpp
  src/document_validation.cpp
  src/frame_sampling.cpp
  src/hermite_segment.cpp
  src/huge_pages.cpp
  src/keyframe_list.cpp
  src/parallel_for.cpp
  src/path_settings.cpp
  src/scene_file.cpp
  src/scene_reference.cpp
  src/segment_time_index.cpp
  src/stale_temporaries.cpp
  src/speed_ramp.cpp
  src/tangents.cpp
  src/timing_solve.cpp
  src/view_direction.cpp
)
add_library(campath::campath ALIAS campath)
target_compile_features(campath PUBLIC cxx_std_20)
set_target_properties(campath PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_include_directories(campath PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(campath PUBLIC glm::glm nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(campath PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# The core never reads errno: without this, every sqrt carries a branch to the library call and
# the quadrature loops (HermiteSegment::speeds) cannot be vectorized.
target_compile_options(campath PRIVATE -fno-math-errno)

# --- install and export: `cmake --install BUILD --prefix P` gives P/lib/cmake/campath/
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS campath EXPORT campathTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/campath DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT campathTargets NAMESPACE campath:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/campath)
configure_package_config_file(cmake/campathConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/campathConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/campath)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/campathConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/campathConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/campathConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/campath)
