# camera-editor: one executable. Headless commands (cli.cpp) need no display; the editor needs GL.
# The editor's GUI-free parts live in camera_editor_model so tests can link them without a window.
add_library(camera_editor_model STATIC
  autosave.cpp
  background_job.cpp
  diagnostic_text.cpp
  editor_config.cpp
  editor_options.cpp
  fly_camera.cpp
  frame_stats.cpp
  keyframe_capture.cpp
  playback.cpp
  recovery.cpp
  test_scene.cpp
  undo_history.cpp
  document_edits.cpp
  view_framing.cpp
)
target_include_directories(camera_editor_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(camera_editor_model PUBLIC camera::core Threads::Threads)
target_compile_options(camera_editor_model PRIVATE -Wall -Wextra)

add_executable(camera-editor
  main.cpp
  cli.cpp
  command_line.cpp
  editor_frame.cpp
  editor_window.cpp
  export_dialog.cpp
  file_actions.cpp
  file_browser.cpp
  gl_program.cpp
  gui_renderer.cpp
  keyframe_sheet_panel.cpp
  main_menu.cpp
  panel_layout.cpp
  path_renderer.cpp
  recovery_prompt.cpp
  render_dialog.cpp
  scene_renderer.cpp
  screenshot.cpp
  shortcuts.cpp
  status_bar.cpp
  toolbar_panel.cpp
  velocity_panel.cpp
  viewport_panel.cpp
  viewport_renderer.cpp
  widget_edit.cpp
)
target_link_libraries(camera-editor PRIVATE camera_editor_model camera::core imgui::imgui stb::stb)
target_compile_options(camera-editor PRIVATE -Wall -Wextra)

# `camera-editor export`: glTF (tinygltf), nerfstudio camera_path.json and CSV.
target_sources(camera-editor PRIVATE export_command.cpp gltf_export.cpp)
target_link_libraries(camera-editor PRIVATE TinyGLTF::TinyGLTF)

# `camera-editor render`: the flythrough drawn offscreen (a framebuffer object in a hidden window)
# to numbered PNGs, or piped to ffmpeg for a video.
target_sources(camera-editor PRIVATE render_command.cpp offscreen_renderer.cpp)
