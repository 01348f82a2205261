// PNG files (image.hpp); GL-free, so image tools link without a GL library.
#include "render/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <stdexcept>

namespace matmesh::viewer {

void writePng(const Image& image, const std::string& path) {
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw std::runtime_error(path + ": cannot write the PNG file");
}

Image readPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  std::uint8_t* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw std::runtime_error(path + ": cannot read the PNG file (" + stbi_failure_reason() + ")");
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + size_t(w) * size_t(h) * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace matmesh::viewer
