// Reading the framebuffer back into an Image (image.hpp), kept apart from the PNG code so that tools
// which only compare PNG files do not need a GL library to link.
#include <cstring>

#include "render/gl.hpp"
#include "render/image.hpp"

namespace matmesh::viewer {

Image readFramebuffer(int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.resize(size_t(width) * size_t(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  // Flip in place, one row of scratch: fresh memory is slow to fault in, a second frame-sized buffer
  // doubled the read-back time.
  const size_t row = size_t(width) * 4;
  std::vector<std::uint8_t> scratch(row);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* top = &img.rgba[size_t(y) * row];
    std::uint8_t* bottom = &img.rgba[size_t(height - 1 - y) * row];
    std::memcpy(scratch.data(), top, row);
    std::memcpy(top, bottom, row);
    std::memcpy(bottom, scratch.data(), row);
  }
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

}  // namespace matmesh::viewer
