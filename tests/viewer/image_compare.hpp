// Comparing rendered images with a tolerance (STYLE.md, golden screenshots): two images match when at
// most 0.1 % of the pixels differ by more than 3/255 in some channel and no pixel differs by more than
// 64/255. Exact bytes hold only for one Mesa build, so a tolerance it must be.
#pragma once

#include <string>

#include "render/image.hpp"

namespace matmesh::viewer::test {

struct ImageDiff {
  bool same_size = false;
  size_t pixels = 0;
  size_t differing = 0;  // pixels with a channel off by more than kSmallDelta
  int max_delta = 0;     // largest channel difference anywhere
  Image diff;            // the expected picture dimmed, differing pixels red (their delta as brightness)
};

constexpr int kSmallDelta = 3;
constexpr double kMaxDifferingFraction = 0.001;
constexpr int kMaxDelta = 64;

ImageDiff compareImages(const Image& expected, const Image& actual);
bool matches(const ImageDiff& d);
/// "12 of 76800 pixels (0.016 %) differ by more than 3/255, the most by 70/255".
std::string describe(const ImageDiff& d);

}  // namespace matmesh::viewer::test
