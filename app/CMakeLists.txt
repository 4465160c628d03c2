# camera-editor: one executable. Headless commands (cli.cpp) need no display; the editor needs GL.
add_executable(camera-editor
  main.cpp
  cli.cpp
)
target_link_libraries(camera-editor PRIVATE camera::core)
target_compile_options(camera-editor PRIVATE -Wall -Wextra)
