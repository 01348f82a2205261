// OSMesa context creation (offscreen.hpp), with the attributes TOOLCHAIN.md verified.
#include "headless/offscreen.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace matmesh::viewer {

OffscreenContext::OffscreenContext(int width, int height) : buffer_(size_t(width) * size_t(height) * 4) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa cannot create an OpenGL 3.3 core context");
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesa cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                             " context current");
  }
  context_ = ctx;
}

OffscreenContext::~OffscreenContext() { OSMesaDestroyContext(static_cast<OSMesaContext>(context_)); }

}  // namespace matmesh::viewer
