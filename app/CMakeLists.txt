# camera-editor: one executable built from one library per layer. Each library links only what
# its folder really uses, so an include that reaches up a layer fails to link:
#   model   editor state, document edits, undo, autosave, config      campath, scene, export-free, no GL/ImGui
#   gfx     GL programs, scene, path and viewport renderers           model + GL loader
#   render  the offscreen flythrough, the ffmpeg pipe                 gfx + GLFW (hidden window)
#   ui      panels, dialogs, window, shortcuts (Dear ImGui)           model, gfx, render, export
#   scene   loading the user's model or point cloud (SceneModel)     campath + Assimp + stb_image, no GL/ImGui
#   cli     headless commands (info, sample, export, render, scene-info)  campath, export, render, scene
#   main.cpp  parse options, init window, load, loop, shutdown
# Data flows one way: panels read EditorState and change the document only through
# model/document_edits (undo, re-bake, PathRevision); renderers take const EditorState& and keep
# the revision they uploaded; the dialogs' state is ui/editor_ui.h's EditorUi, next to the model.
find_package(Threads REQUIRED)
set(CAMERA_EDITOR_WARNINGS -Wall -Wextra)

add_library(editor_model STATIC
  model/autosave.cpp
  model/clip_planes.cpp
  model/background_job.cpp
  model/demo_scene.cpp
  model/count_text.cpp
  model/diagnostic_text.cpp
  model/disk_watch.cpp
  model/document_edits.cpp
  model/edit_description.cpp
  model/editor_config.cpp
  model/editor_options.cpp
  model/file_identity.cpp
  model/fly_camera.cpp
  model/frame_stats.cpp
  model/ground_plane.cpp
  model/keyframe_capture.cpp
  model/motion_detail.cpp
  model/keyframe_field.cpp
  model/key_selection.cpp
  model/orbit_edits.cpp
  model/key_markers.cpp
  model/key_times.cpp
  model/loaded_document.cpp
  model/prefix_sums.cpp
  model/timed_keys.cpp
  model/label_thinning.cpp
  model/screen_cells.cpp
  model/screen_projection.cpp
  model/path_insertion.cpp
  model/path_revision.cpp
  model/playback.cpp
  model/point_pick.cpp
  model/recovery.cpp
  model/scene_loader.cpp
  model/transform_edits.cpp
  model/undo_history.cpp
  model/velocity_drag.cpp
  model/velocity_samples.cpp
  model/selection_edits.cpp
  model/timeline_view.cpp
  model/bench_edit.cpp
  model/user_scene.cpp
  model/view_framing.cpp
  model/view_navigation.cpp
)
target_include_directories(editor_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(editor_model PUBLIC campath::campath editor_scene Threads::Threads)
target_compile_options(editor_model PRIVATE ${CAMERA_EDITOR_WARNINGS})

# The user's scene: meshes through Assimp, point clouds and splats through our own PLY reader.
find_package(assimp REQUIRED)
find_package(meshoptimizer REQUIRED)  # Debian libmeshoptimizer-dev: the simplified meshes drawn while moving
add_library(editor_scene STATIC
  scene/assimp_import.cpp
  scene/gltf_reader.cpp
  scene/ply_reader.cpp
  scene/scene_load.cpp
  scene/scene_lod.cpp
  scene/scene_model.cpp
  scene/scene_placement.cpp
  scene/scene_raycast.cpp
  scene/texture_image.cpp
)
target_include_directories(editor_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(editor_scene PUBLIC campath::campath PRIVATE assimp::assimp meshoptimizer::meshoptimizer stb::stb)
target_compile_options(editor_scene PRIVATE ${CAMERA_EDITOR_WARNINGS})

add_library(editor_gfx STATIC
  gfx/gl_program.cpp
  gfx/model_renderer.cpp
  gfx/path_geometry.cpp
  gfx/path_renderer.cpp
  gfx/scene_renderer.cpp
  gfx/screenshot.cpp
  gfx/splat_detail.cpp
  gfx/splat_layer.cpp
  gfx/splat_renderer.cpp
  gfx/splat_sort.cpp
  gfx/viewport_renderer.cpp
)
target_link_libraries(editor_gfx PUBLIC editor_model gl::loader PRIVATE stb::stb)
target_compile_options(editor_gfx PRIVATE ${CAMERA_EDITOR_WARNINGS})

add_library(editor_render STATIC
  render/ffmpeg_pipe.cpp
  render/flythrough.cpp
  render/offscreen_renderer.cpp
  render/png_encoder.cpp
  render/png_writer_pool.cpp
)
target_link_libraries(editor_render PUBLIC editor_gfx glfw PRIVATE libdeflate::libdeflate)
target_compile_options(editor_render PRIVATE ${CAMERA_EDITOR_WARNINGS})

add_library(editor_ui STATIC
  ui/dock_layout.cpp
  ui/editor_frame.cpp
  ui/editor_window.cpp
  ui/gui_renderer.cpp
  ui/shortcuts.cpp
  ui/system_clipboard.cpp
  ui/dialogs/export_dialog.cpp
  ui/dialogs/file_actions.cpp
  ui/dialogs/file_browser.cpp
  ui/dialogs/file_change_prompt.cpp
  ui/dialogs/orbit_dialog.cpp
  ui/dialogs/output_settings_rows.cpp
  ui/dialogs/recovery_prompt.cpp
  ui/dialogs/render_dialog.cpp
  ui/dialogs/transform_dialog.cpp
  ui/panels/keyframe_list_panel.cpp
  ui/panels/keyframe_sheet_panel.cpp
  ui/panels/main_menu.cpp
  ui/panels/number_fields.cpp
  ui/panels/path_settings_panel.cpp
  ui/panels/scene_panel.cpp
  ui/panels/status_bar.cpp
  ui/panels/toolbar_panel.cpp
  ui/panels/timeline_panel.cpp
  ui/panels/velocity_curves_panel.cpp
  ui/panels/viewport_panel.cpp
  ui/panels/widget_edit.cpp
)
target_link_libraries(editor_ui PUBLIC editor_model editor_gfx editor_render campath::export imgui::imgui implot::implot imguizmo::imguizmo)
target_compile_options(editor_ui PRIVATE ${CAMERA_EDITOR_WARNINGS})

add_library(editor_cli STATIC
  cli/cli.cpp
  cli/command_line.cpp
  cli/export_command.cpp
  cli/import_command.cpp
  cli/render_command.cpp
  cli/scene_info_command.cpp
)
target_include_directories(editor_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(editor_cli PUBLIC campath::campath campath::export editor_render editor_scene glfw)
target_compile_options(editor_cli PRIVATE ${CAMERA_EDITOR_WARNINGS})

add_executable(camera-editor main.cpp)
target_link_libraries(camera-editor PRIVATE editor_ui editor_cli editor_gfx editor_model stb::stb)
target_compile_options(camera-editor PRIVATE ${CAMERA_EDITOR_WARNINGS})
