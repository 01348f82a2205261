// The meshes of one input as an SVG picture, for reading by eye (mesh_io.hpp): every cell outlined and
// filled by its quality (mesh_file.hpp: the radius ratio) from red (0) through yellow to green (1), the
// boundary edges drawn thicker, and a legend with the colour bar and the least and mean quality. A coarse
// mesh's cells are polygons through their corners and mid-side nodes. As in `matmesh mat`'s pictures, y
// is flipped so that the picture looks like the input, and lengths are relative to a diagonal of 1000
// units; coordinates have 10 significant digits, ample for a picture.
#include "mesh_file.hpp"
#include "svg_picture.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace matmesh::io {
namespace {

using svg::escapeXml;
using svg::Frame;
using svg::num;




// Quality q in [0, 1] as a colour: red (bad), yellow (0.5), green (good), after ColorBrewer's RdYlGn.
std::string qualityColour(double q) {
  constexpr std::array<std::array<double, 3>, 3> stops{{{215, 48, 39}, {254, 224, 139}, {26, 152, 80}}};
  q = std::clamp(q, 0.0, 1.0);
  const int i = q < 0.5 ? 0 : 1;
  const double s = q < 0.5 ? 2 * q : 2 * q - 1;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(std::lround(stops[i][0] + s * (stops[i + 1][0] - stops[i][0]))),
                static_cast<int>(std::lround(stops[i][1] + s * (stops[i + 1][1] - stops[i][1]))),
                static_cast<int>(std::lround(stops[i][2] + s * (stops[i + 1][2] - stops[i][2]))));
  return buf;
}

// The cell's outline: corners, with the mid-side node after each corner in a coarse mesh.
std::vector<int> outline(const MeshFileCell& c) {
  const int corners = c.type == CellType::Quad8 ? 4 : 3;
  std::vector<int> out;
  for (int k = 0; k < corners; ++k) {
    out.push_back(c.nodes[k]);
    if (c.type != CellType::Triangle) out.push_back(c.nodes[corners + k]);
  }
  return out;
}

}  // namespace

std::string meshSvg(const MeshFile& f, const std::string& title) {
  Box box;
  for (Vec2 p : f.nodes) box.add(p);
  if (box.empty()) box.add(Vec2{0.0, 0.0});
  constexpr double kDiag = 1000.0;
  const Frame frame{box.min, box.max.y, box.diagonal() > 0 ? kDiag / box.diagonal() : 1.0, 0.04 * kDiag};
  const double font = 0.026 * kDiag, row = 1.6 * font;
  const double bar_h = 0.3 * kDiag, bar_w = 0.03 * kDiag, legend_w = 0.34 * kDiag;
  const double legend_h = 2 * row + bar_h + 4 * row;

  // Cell edges a twentieth of the mean side, so that a fine mesh's colours still show between them.
  double sides = 0.0, least = 1.0, mean = 0.0;
  size_t side_count = 0;
  for (const MeshFileCell& c : f.cells) {
    const int corners = c.type == CellType::Quad8 ? 4 : 3;
    for (int k = 0; k < corners; ++k)
      sides += distance(f.nodes[c.nodes[k]], f.nodes[c.nodes[(k + 1) % corners]]) * frame.scale;
    side_count += corners;
    least = std::min(least, c.quality);
    mean += c.quality;
  }
  if (!f.cells.empty()) mean /= static_cast<double>(f.cells.size());
  const double w_cell = std::clamp(side_count > 0 ? 0.05 * sides / side_count : 1.5, 0.02, 1.5);
  const double w_boundary = std::max(0.004 * kDiag, 3 * w_cell);

  const double width = box.size().x * frame.scale + 2 * frame.pad + legend_w;
  const double height = std::max(box.size().y * frame.scale, legend_h) + 2 * frame.pad;
  const double px = 800.0 / std::max(width, height);
  std::string s;
  s.reserve(2 * f.textSize());  // a polygon's points are longer than its node numbers
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + num(width) + " " + num(height) +
       "\" width=\"" + num(width * px) + "\" height=\"" + num(height * px) + "\">\n";
  s += "<title>" + escapeXml(oneLine(title)) + "</title>\n";
  s += "<rect width=\"" + num(width) + "\" height=\"" + num(height) + "\" fill=\"#ffffff\"/>\n";
  s += "<defs>\n<linearGradient id=\"quality-ramp\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (int k = 0; k <= 8; ++k)
    s += "<stop offset=\"" + num(k / 8.0) + "\" stop-color=\"" + qualityColour(k / 8.0) + "\"/>";
  s += "</linearGradient>\n</defs>\n";

  s += "<g id=\"cells\" stroke=\"#404040\" stroke-width=\"" + num(w_cell) + "\" stroke-linejoin=\"round\">\n";
  for (const MeshFileCell& c : f.cells) {
    std::string pts;
    for (int n : outline(c)) pts += (pts.empty() ? "" : " ") + frame.xy(f.nodes[n]);
    s += "<polygon fill=\"" + qualityColour(c.quality) + "\" points=\"" + pts + "\"/>\n";
  }
  s += "</g>\n";

  s += "<g id=\"boundary\" fill=\"none\" stroke=\"#000000\" stroke-width=\"" + num(w_boundary) +
       "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  for (int region = 1; region <= f.regions; ++region) {
    std::string d;
    for (const MeshFileEdge& e : f.boundary) {
      if (e.region != region) continue;
      d += "M" + frame.xy(f.nodes[e.nodes[0]]);
      if (f.coarse) d += "L" + frame.xy(f.nodes[e.nodes[2]]);
      d += "L" + frame.xy(f.nodes[e.nodes[1]]);
    }
    if (!d.empty()) s += "<path d=\"" + d + "\"/>\n";
  }
  s += "</g>\n";

  const double lx = box.size().x * frame.scale + frame.pad + 0.06 * kDiag;
  double ly = frame.pad;
  auto text = [&](double x, double y, const std::string& t) {
    return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(font) +
           "\" font-family=\"sans-serif\" dominant-baseline=\"middle\">" + escapeXml(oneLine(t)) + "</text>\n";
  };
  char stats[2][64];
  std::snprintf(stats[0], sizeof stats[0], "least %.3f", f.cells.empty() ? 0.0 : least);
  std::snprintf(stats[1], sizeof stats[1], "mean %.3f", mean);
  s += "<g id=\"legend\">\n";
  s += text(lx, ly + 0.5 * font, f.coarse ? "cell quality" : "radius ratio");
  ly += row;
  s += "<rect x=\"" + num(lx) + "\" y=\"" + num(ly) + "\" width=\"" + num(bar_w) + "\" height=\"" +
       num(bar_h) + "\" fill=\"url(#quality-ramp)\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
  s += text(lx + bar_w + 0.5 * font, ly + 0.5 * font, "1");
  s += text(lx + bar_w + 0.5 * font, ly + bar_h - 0.5 * font, "0");
  ly += bar_h + row;
  s += text(lx, ly, stats[0]);
  ly += row;
  s += text(lx, ly, stats[1]);
  ly += row;
  s += text(lx, ly,
            std::to_string(f.cells.size()) + (f.coarse ? " cells, " : " triangles, ") +
                std::to_string(f.nodes.size()) + " nodes");
  s += "</g>\n</svg>\n";
  return s;
}

}  // namespace matmesh::io
