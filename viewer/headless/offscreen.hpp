// An OSMesa off-screen OpenGL context: a 3.3+ core profile (4.5 on llvmpipe) rendering into a CPU
// buffer, with no window system at all. The binary that uses it must not link libGL (TOOLCHAIN.md).
#pragma once

#include <vector>

namespace matmesh::viewer {

class OffscreenContext {
 public:
  /// Creates the context with a 24-bit depth and 8-bit stencil buffer (the renderer's fills) and makes
  /// it current; throws std::runtime_error when OSMesa cannot.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque so <GL/osmesa.h> (which drags in <GL/gl.h>)
                             // stays out of files that include <GL/glcorearb.h>
  std::vector<unsigned char> buffer_;
};

}  // namespace matmesh::viewer
