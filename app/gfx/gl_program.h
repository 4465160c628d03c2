#pragma once
#include <string>

#include <glad/gl.h>

namespace app {

// Compile and link a GLSL 330 core program from vertex and fragment source. Returns 0 and writes
// the compiler's log to `error` on failure.
GLuint buildProgram(const char* vertexSource, const char* fragmentSource, std::string& error);

}  // namespace app
