// matmesh-viewer-image-diff EXPECTED.png ACTUAL.png DIFF.png: exit 0 when the two match within the
// golden tolerance (image_compare.hpp), 1 with the numbers and DIFF.png written when they do not. The
// window smoke test uses it to check that the real window and the headless binary draw the same.
#include <iostream>

#include "image_compare.hpp"

int main(int argc, char** argv) {
  using namespace matmesh::viewer;
  if (argc != 4) {
    std::cerr << "usage: matmesh-viewer-image-diff EXPECTED.png ACTUAL.png DIFF.png\n";
    return 2;
  }
  try {
    const test::ImageDiff d = test::compareImages(readPng(argv[1]), readPng(argv[2]));
    std::cout << test::describe(d) << "\n";
    if (test::matches(d)) return 0;
    if (d.same_size) writePng(d.diff, argv[3]);
    return 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
