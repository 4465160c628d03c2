# GUI tests: the editor's GUI-free model (unit tests), a screenshot of the real window, and the
# editor driven by real key presses under Xvfb. The window tests start their own Xvfb (tests/support/with_xvfb.sh),
# so they pass with or without a DISPLAY.

add_executable(png_check png_check.cpp)
target_link_libraries(png_check PRIVATE stb::stb)
add_executable(make_scene make_scene.cpp)
target_link_libraries(make_scene PRIVATE campath::campath)

# app::GuiRenderer (kept panel pixels) against ImGui's backend, frame by frame (needs a display).
add_executable(gui_renderer_tests gui_renderer_tests.cpp)
target_link_libraries(gui_renderer_tests PRIVATE editor_ui doctest::doctest)
target_compile_options(gui_renderer_tests PRIVATE -Wall -Wextra)

find_program(XVFB_RUN Xvfb)
set(WITH_XVFB ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh)
find_program(XDOTOOL xdotool)
find_program(PYTHON3 python3)
set(GUI_SCENE ${PROJECT_SOURCE_DIR}/assets/demo.json)

if(XVFB_RUN)
  add_test(NAME "gui: screenshot shows the scene and the path"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.sh $<TARGET_FILE:camera-editor> $<TARGET_FILE:png_check>
            ${GUI_SCENE} ${CMAKE_CURRENT_BINARY_DIR}/screenshot.png)
  set_tests_properties("gui: screenshot shows the scene and the path" PROPERTIES TIMEOUT 180 LABELS gui RUN_SERIAL TRUE)
  if(PYTHON3)  # issue 21: a 3DGS scene in --screenshot (as splats, as points) and in render --scene
    add_test(NAME "gui: a splat scene as splats and as points (screenshot) and in render --scene"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/splat_view_test.sh $<TARGET_FILE:camera-editor> ${CMAKE_CURRENT_BINARY_DIR}/splat_view)
    set_tests_properties("gui: a splat scene as splats and as points (screenshot) and in render --scene" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
  endif()
  add_test(NAME "gui: bench 1000 keyframes"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_test.sh $<TARGET_FILE:camera-editor> $<TARGET_FILE:make_scene>
            ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties("gui: bench 1000 keyframes" PROPERTIES TIMEOUT 300 LABELS "gui;benchmark" RUN_SERIAL TRUE)
  add_test(NAME "gui: kept panel pixels equal drawing them, frame by frame"
    COMMAND ${WITH_XVFB} $<TARGET_FILE:gui_renderer_tests>)
  set_tests_properties("gui: kept panel pixels equal drawing them, frame by frame" PROPERTIES TIMEOUT 120 LABELS gui RUN_SERIAL TRUE)
  if(XDOTOOL AND PYTHON3)
    # issue 21: the View menu's Splats as points / as splats, kept after a restart
    add_test(NAME "gui: View > Splats as points, restart, View > Splats as splats: the viewport follows"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/splat_menu_test.sh $<TARGET_FILE:camera-editor> ${CMAKE_CURRENT_BINARY_DIR}/splat_menu)
    set_tests_properties("gui: View > Splats as points, restart, View > Splats as splats: the viewport follows"
      PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    add_test(NAME "gui: as a person would (fly, Ctrl+N, Ctrl+S, Ctrl+Q)"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/person_test.sh $<TARGET_FILE:camera-editor> ${GUI_SCENE})
    set_tests_properties("gui: as a person would (fly, Ctrl+N, Ctrl+S, Ctrl+Q)" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    # Issue 14's first-use items driven by real keys: shortcuts through an open menu, Insert on the
    # path, a letter typed into a text field.
    foreach(first_use_case IN ITEMS "menu|with a menu open F is ignored, Esc closes it, Ctrl+N inserts"
                                    "insert|Insert puts the new key on the path (checked with sample)"
                                    "typing|a letter typed into a text field does not act on the view"
                                    "save-errors|saving a path with errors asks, Esc cancels, Save anyway writes")
      string(REPLACE "|" ";" parts "${first_use_case}")
      list(GET parts 0 name)
      list(GET parts 1 what)
      add_test(NAME "gui: first use: ${what}"
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/first_use_test.sh $<TARGET_FILE:camera-editor> ${GUI_SCENE} ${name})
      set_tests_properties("gui: first use: ${what}" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    endforeach()
    add_test(NAME "gui: autosave, SIGKILL, restore with Enter, save"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/recovery_test.sh $<TARGET_FILE:camera-editor> ${GUI_SCENE})
    set_tests_properties("gui: autosave, SIGKILL, restore with Enter, save" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    # Mouse: look (right drag), orbit (middle drag, Alt + left drag), a tangent handle drag;
    # each checks what the editor saved. The dock case (a tab dragged to another dock node, kept
    # after a restart) is below: it checks screen captures too.
    set(MOUSE_TEST ${CMAKE_CURRENT_SOURCE_DIR}/mouse_test.sh)
    foreach(mouse_case IN ITEMS "look|right drag turns the view 15 degrees"
                                "orbit|middle drag orbits the point under the cursor"
                                "orbit-alt|Alt + left drag orbits the point under the cursor")
      string(REPLACE "|" ";" parts "${mouse_case}")
      list(GET parts 0 name)
      list(GET parts 1 what)
      add_test(NAME "gui: mouse: ${what}" COMMAND ${MOUSE_TEST} $<TARGET_FILE:camera-editor> ${GUI_SCENE} ${name})
      set_tests_properties("gui: mouse: ${what}" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    endforeach()
    find_program(FFMPEG ffmpeg)
    if(FFMPEG)  # the handles are found in a screen capture
      add_test(NAME "gui: mouse: dragging a tangent handle lengthens the tangent"
        COMMAND ${MOUSE_TEST} $<TARGET_FILE:camera-editor> ${CMAKE_CURRENT_SOURCE_DIR}/tangent_scene.json tangent)
      set_tests_properties("gui: mouse: dragging a tangent handle lengthens the tangent" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
      add_test(NAME "gui: mouse: a panel's tab dragged to another dock node stays there after a restart"
        COMMAND ${MOUSE_TEST} $<TARGET_FILE:camera-editor> ${GUI_SCENE} dock)
      set_tests_properties("gui: mouse: a panel's tab dragged to another dock node stays there after a restart" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
      add_test(NAME "gui: mouse: the gizmo's X arrow moves every selected key by the same offset"
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gizmo_test.sh $<TARGET_FILE:camera-editor> ${GUI_SCENE})
      set_tests_properties("gui: mouse: the gizmo's X arrow moves every selected key by the same offset" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
      add_test(NAME "gui: mouse: Window menu hides a panel, kept after a restart; Reset layout"
        COMMAND ${MOUSE_TEST} $<TARGET_FILE:camera-editor> ${GUI_SCENE} window-menu)
      set_tests_properties("gui: mouse: Window menu hides a panel, kept after a restart; Reset layout" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    endif()
    if(FFMPEG)  # the point is found in a screen capture
      add_test(NAME "gui: mouse: dragging a key's point on the velocity curve sets its velocity, one undo step"
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/curve_drag_test.sh $<TARGET_FILE:camera-editor> ${GUI_SCENE}
                ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties("gui: mouse: dragging a key's point on the velocity curve sets its velocity, one undo step"
        PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
      # Multi-key selection, the clipboard and the timeline (markers and glyphs found by colour).
      foreach(mode_name IN ITEMS
          "box-delete|box-select three keys in the viewport and delete them: the saved file has n-3 keys"
          "copy-paste|copy two keys in the timeline selection, paste: the saved file has them twice"
          "timeline-drag|drag a timeline marker: the saved pinned durations are the new times, one undo step")
        string(REPLACE "|" ";" parts "${mode_name}")
        list(GET parts 0 mode)
        list(GET parts 1 name)
        add_test(NAME "gui: selection: ${name}"
          COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/selection_test.sh $<TARGET_FILE:camera-editor> ${mode} ${CMAKE_CURRENT_BINARY_DIR})
        set_tests_properties("gui: selection: ${name}" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
      endforeach()
    endif()
    add_test(NAME "gui: File > Render, progress modal, Escape cancels"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_dialog_test.sh $<TARGET_FILE:camera-editor> ${GUI_SCENE})
    set_tests_properties("gui: File > Render, progress modal, Escape cancels" PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    add_test(NAME "gui: Edit > New orbit..., Enter, Ctrl+S: 8 keys on the circle, every frame looking at the centre"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/orbit_test.sh $<TARGET_FILE:camera-editor> ${GUI_SCENE} ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties("gui: Edit > New orbit..., Enter, Ctrl+S: 8 keys on the circle, every frame looking at the centre"
      PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    add_test(NAME "gui: New orbit's Pick in scene: a click on the ground is the saved centre; Esc cancels a pick"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/orbit_pick_test.sh $<TARGET_FILE:camera-editor> ${GUI_SCENE} ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties("gui: New orbit's Pick in scene: a click on the ground is the saved centre; Esc cancels a pick"
      PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    add_test(NAME "gui: Edit > Transform selection... 90 degrees: every key rotated about the selection's centre"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transform_rotate_test.sh $<TARGET_FILE:camera-editor> ${GUI_SCENE})
    set_tests_properties("gui: Edit > Transform selection... 90 degrees: every key rotated about the selection's centre"
      PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
    add_test(NAME "gui: File > Import into a new document, Ctrl+Z undoes it in one step"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/import_test.sh $<TARGET_FILE:camera-editor> ${PROJECT_SOURCE_DIR}/assets/demo.json)
    set_tests_properties("gui: File > Import into a new document, Ctrl+Z undoes it in one step" PROPERTIES TIMEOUT 300 LABELS gui)
  else()
    add_skipped_test("gui: window tests driven by real keys and mouse"
                     "xdotool or python3 not found (apt-get install xdotool python3): the key and mouse tests did not run")
  endif()
else()
  add_skipped_test("gui: window tests under Xvfb"
                   "Xvfb not found (apt-get install xvfb): no screenshot, key or mouse test ran")
endif()
