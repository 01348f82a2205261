// SVG of the offset (grass-fire) contours of paper 3.2 at one distance (offsets_svg.hpp), written by the
// viewer's File → Export.
#include <matmesh/offsets_svg.hpp>

#include <cstdio>
#include <sstream>

namespace matmesh::io {
namespace {

// Coordinates with ten significant digits: exact enough to read back, short enough to read.
std::ostream& num(std::ostream& os, double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return os << b;
}

// World (x, y) in SVG's frame: y negated, so the viewBox below is the mirrored bounding box.
void xy(std::ostream& os, Vec2 p) {
  num(os, p.x) << ",";
  num(os, -p.y);
}

// An arc from the current point to its end: SVG's sweep flag 1 is clockwise on screen, which is
// counter-clockwise in the world once y is mirrored. A full circle is two half arcs.
void arcTo(std::ostream& os, const Arc& a) {
  auto piece = [&](Vec2 to, bool large) {
    os << " A";
    num(os, a.radius) << ",";
    num(os, a.radius) << " 0 " << (large ? 1 : 0) << " " << (a.ccw ? 1 : 0) << " ";
    xy(os, to);
  };
  if (a.isFullCircle()) {
    piece(a.at(0.5), false);
    piece(a.end, false);
  } else {
    piece(a.end, std::abs(a.sweep()) > kPi);
  }
}

void pathData(std::ostream& os, const Loop& loop) {
  if (loop.elements.empty()) return;
  os << " M";
  xy(os, startPoint(loop.elements.front()));
  for (const Element& e : loop.elements) {
    if (const auto* a = std::get_if<Arc>(&e)) {
      arcTo(os, *a);
    } else {  // the MAT's shapes and contours hold lines and arcs only
      os << " L";
      xy(os, endPoint(e));
    }
  }
  os << " Z";
}

}  // namespace

std::string offsetsToSvg(const std::vector<pipeline::Region>& regions, double h, const std::string& title) {
  Box box;
  for (const pipeline::Region& d : regions) box.add(d.shape.boundingBox());
  if (box.empty()) box.add({0.0, 0.0});
  const double size = std::max(box.diagonal(), 1e-300), pad = 0.02 * size;
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"";
  num(os, box.min.x - pad) << " ";
  num(os, -box.max.y - pad) << " ";
  num(os, box.size().x + 2 * pad) << " ";
  num(os, box.size().y + 2 * pad) << "\">\n<title>offset contours at h = ";
  num(os, h) << " of " << title << "</title>\n<g fill=\"none\" stroke-width=\"";
  num(os, 0.004 * size) << "\">\n";
  for (const pipeline::Region& d : regions) {
    os << "<path stroke=\"#333\" d=\"";
    pathData(os, d.shape.outer);
    for (const Loop& hole : d.shape.holes) pathData(os, hole);
    os << "\"/>\n";
    if (!d.axis.error.empty()) continue;
    for (const OffsetContour& c : offsetContours(d.axis, h)) {
      os << "<path stroke=\"#e07020\" d=\"";
      pathData(os, c.loop);
      os << "\"/>\n";
    }
  }
  os << "</g>\n</svg>\n";
  return os.str();
}

}  // namespace matmesh::io
