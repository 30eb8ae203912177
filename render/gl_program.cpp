#include "render/gl_program.hpp"

#include <string>

#include "render/image.hpp"

namespace triax::render {

const char* const kOverlayVertexShader = R"(#version 330 core
layout(location = 0) in vec2 pos;  // pixels, origin top left
layout(location = 1) in vec4 color;
uniform vec2 size;
out vec4 v_color;
void main() {
  v_color = color;
  gl_Position = vec4(pos.x / size.x * 2.0 - 1.0, 1.0 - pos.y / size.y * 2.0, 0.0, 1.0);
}
)";

const char* const kVertexColorFragmentShader = R"(#version 330 core
in vec4 v_color;
out vec4 frag;
void main() { frag = v_color; }
)";

namespace {

GLuint compile(GLenum type, const char* src, const char* what) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw RenderError(std::string("shader ") + what + " does not compile: " + log);
  }
  return s;
}

}  // namespace

GLuint link_program(const char* vs, const char* fs, const char* what) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs, what), f = compile(GL_FRAGMENT_SHADER, fs, what);
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    throw RenderError(std::string("shader program ") + what + " does not link: " + log);
  }
  return p;
}

}  // namespace triax::render
