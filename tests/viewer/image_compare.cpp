// Image comparison with the golden tolerance (image_compare.hpp).
#include "image_compare.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace matmesh::viewer::test {

ImageDiff compareImages(const Image& expected, const Image& actual) {
  ImageDiff d;
  d.same_size = expected.width == actual.width && expected.height == actual.height;
  if (!d.same_size) return d;
  d.pixels = size_t(expected.width) * size_t(expected.height);
  d.diff = expected;
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const std::uint8_t* e = expected.pixel(x, y);
      const std::uint8_t* a = actual.pixel(x, y);
      int delta = 0;
      for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(int(e[c]) - int(a[c])));
      d.max_delta = std::max(d.max_delta, delta);
      std::uint8_t* out = d.diff.pixel(x, y);
      if (delta > kSmallDelta) {
        ++d.differing;
        out[0] = std::uint8_t(std::min(255, 128 + 2 * delta));
        out[1] = out[2] = 0;
      } else {
        for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(e[c] / 4);
      }
      out[3] = 255;
    }
  }
  return d;
}

bool matches(const ImageDiff& d) {
  return d.same_size && double(d.differing) <= kMaxDifferingFraction * double(d.pixels) &&
         d.max_delta <= kMaxDelta;
}

std::string describe(const ImageDiff& d) {
  if (!d.same_size) return "the images differ in size";
  char text[200];
  std::snprintf(text, sizeof text,
                "%zu of %zu pixels (%.3f %%) differ by more than %d/255, the most by %d/255", d.differing,
                d.pixels, 100.0 * double(d.differing) / double(d.pixels), kSmallDelta, d.max_delta);
  return text;
}

}  // namespace matmesh::viewer::test
