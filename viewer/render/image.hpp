// RGBA8 images: read back from the framebuffer (screenshots, golden tests) and PNG files through
// stb_image_write / stb_image (Debian's libstb carries the implementations).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace matmesh::viewer {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows from the top, 4 bytes a pixel

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  std::uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

/// The current read framebuffer's colour (GL_BACK of a window before swapping, or the OSMesa buffer),
/// `width` × `height` from the bottom-left corner, rows flipped to top-first and alpha set to 255 (the
/// picture on screen is opaque).
Image readFramebuffer(int width, int height);

/// Writes a PNG; throws std::runtime_error naming the path when it cannot.
void writePng(const Image& image, const std::string& path);

/// Reads a PNG (any channel count, converted to RGBA); throws std::runtime_error naming the path.
Image readPng(const std::string& path);

}  // namespace matmesh::viewer
