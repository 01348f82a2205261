// Shader compilation and linking with readable errors (program.hpp).
#include "render/program.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "render/shaders.hpp"

namespace matmesh::viewer {
namespace {

std::string infoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(size_t(std::max(length, 1)));
  if (is_program)
    glGetProgramInfoLog(object, GLsizei(log.size()), nullptr, log.data());
  else
    glGetShaderInfoLog(object, GLsizei(log.size()), nullptr, log.data());
  return log.data();
}

GLuint compile(GLenum kind, std::string_view file) {
  const std::string_view text = shaderSource(file);
  const GLchar* src = text.data();
  const GLint len = GLint(text.size());
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &src, &len);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(shader, false);
    glDeleteShader(shader);
    throw std::runtime_error("shaders/" + std::string(file) + ": " + log);
  }
  return shader;
}

}  // namespace

Program::Program(std::string_view vertex, std::string_view fragment) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(id_, true);
    glDeleteProgram(id_);
    throw std::runtime_error("linking shaders/" + std::string(vertex) + " with " + std::string(fragment) +
                             ": " + log);
  }
}

Program::~Program() { glDeleteProgram(id_); }

GLint Program::uniform(const char* name) {
  auto it = uniforms_.find(name);
  if (it == uniforms_.end()) it = uniforms_.emplace(name, glGetUniformLocation(id_, name)).first;
  return it->second;
}

}  // namespace matmesh::viewer
