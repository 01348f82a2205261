// What the SVG pictures written by matmesh share (write_mat.cpp's medial axis, write_mesh_svg.cpp's
// mesh): numbers short enough for a picture, the frame from drawing to picture, XML text escaping.
#pragma once

#include <array>
#include <charconv>
#include <matmesh/geometry.hpp>
#include <string>

namespace matmesh::io::svg {

/// A coordinate for a picture: 10 significant digits (a picture needs no more, and the files stay small).
inline std::string num(double v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 10);
  return std::string(buf.data(), r.ptr);
}

/// From the shape to the picture: y flipped (SVG's points down) so the picture looks like the input,
/// scaled, and padded.
struct Frame {
  Vec2 min;
  double max_y = 0.0, scale = 1.0, pad = 0.0;
  Vec2 map(Vec2 p) const { return {(p.x - min.x) * scale + pad, (max_y - p.y) * scale + pad}; }
  std::string xy(Vec2 p) const {
    const Vec2 q = map(p);
    return num(q.x) + "," + num(q.y);
  }
};

/// Text for an XML element or attribute.
inline std::string escapeXml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace matmesh::io::svg
