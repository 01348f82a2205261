// A linked GLSL program built from two embedded shaders, with its uniform locations cached.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>

#include "render/gl.hpp"

namespace matmesh::viewer {

class Program {
 public:
  /// Compiles and links shaders/`vertex` and shaders/`fragment`; throws std::runtime_error carrying the
  /// file name and the driver's log when either fails. Needs a current GL 3.3 core context.
  Program(std::string_view vertex, std::string_view fragment);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const { glUseProgram(id_); }
  /// Location of a uniform (-1 when the driver optimised it away, which GL then ignores).
  GLint uniform(const char* name);

 private:
  GLuint id_ = 0;
  std::unordered_map<std::string, GLint> uniforms_;
};

}  // namespace matmesh::viewer
