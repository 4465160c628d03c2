# `camera-editor render`: PNG frames and video against `sample`, and a rendered frame against the
# editor's screenshot of the same pose. GL runs start their own Xvfb.
# Tests that start Xvfb go through tests/support/with_xvfb.sh: the server picks a free display itself,
# so parallel runs cannot share one (`xvfb-run -a` could: seen under ctest -j2). They stay serial for timing.
add_executable(render_image_check render_image_check.cpp)
target_link_libraries(render_image_check PRIVATE stb::stb)
target_compile_options(render_image_check PRIVATE -Wall -Wextra)

find_program(XVFB_RUN Xvfb)
set(WITH_XVFB ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh)
set(RENDER_SCENE ${PROJECT_SOURCE_DIR}/assets/demo.json)
set(RENDER_TEST ${CMAKE_CURRENT_SOURCE_DIR}/render_test.sh)

function(render_test mode name needs_display)
  if(needs_display AND NOT XVFB_RUN)
    add_skipped_test("render: ${name}" "Xvfb not found (apt-get install xvfb): this render test needs a display")
    return()
  endif()
  add_test(NAME "render: ${name}"
    COMMAND ${RENDER_TEST} ${mode} $<TARGET_FILE:camera-editor> $<TARGET_FILE:render_image_check> ${RENDER_SCENE}
            ${CMAKE_CURRENT_BINARY_DIR}/${mode})
  set_tests_properties("render: ${name}" PROPERTIES TIMEOUT 400 LABELS render SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endfunction()

render_test(frames "PNG frames, one per sample row, not blank" TRUE)
render_test(video "mp4 with one frame per sample row (ffprobe)" TRUE)
render_test(screenshot "a rendered frame equals the editor's look-through screenshot" TRUE)
render_test(chunks "--frames: chunks 0:13, 13:27, 27:40 equal the whole 0:40 byte for byte" TRUE)
render_test(usage "bad usage, odd video size, missing ffmpeg, no keyframes" FALSE)

# renderPath as the editor's File > Render calls it (progress, Cancel, the caller's context).
add_executable(render_api_tests render_api_tests.cpp)
target_link_libraries(render_api_tests PRIVATE editor_render stb::stb doctest::doctest)
target_compile_definitions(render_api_tests PRIVATE RENDER_SCENE="${RENDER_SCENE}"
                                                   RENDER_WORK="${CMAKE_CURRENT_BINARY_DIR}/api")
target_compile_options(render_api_tests PRIVATE -Wall -Wextra)
if(XVFB_RUN)
  add_test(NAME "render: renderPath progress, Cancel and the caller's GL context"
    COMMAND ${WITH_XVFB} $<TARGET_FILE:render_api_tests>)
  set_tests_properties("render: renderPath progress, Cancel and the caller's GL context" PROPERTIES TIMEOUT 300 LABELS render RUN_SERIAL TRUE)
endif()

# The PNG encoder of rendered frames (libdeflate), decoded by stb_image: lossless at every level
# and filter, the same pixels as stb_image_write gave. No display needed.
add_executable(png_encoder_tests png_encoder_tests.cpp)
target_link_libraries(png_encoder_tests PRIVATE editor_render stb::stb doctest::doctest)
target_compile_definitions(png_encoder_tests PRIVATE
  CAMERA_EDITOR_SCREENSHOT="${PROJECT_SOURCE_DIR}/assets/editor-screenshot.png")
target_compile_options(png_encoder_tests PRIVATE -Wall -Wextra)
add_test(NAME "render: PNG encoder lossless at every level and filter" COMMAND png_encoder_tests)
set_tests_properties("render: PNG encoder lossless at every level and filter" PROPERTIES LABELS render TIMEOUT 300)
