// Writers of the medial axis transform (Gursoy & Patrikalakis 3.1-3.4): the JSON document, streamed, and
// the SVG picture of `matmesh mat`, with the exact branch curves (conics) as the polylines of
// mat_sample.hpp.
#include <matmesh/io.hpp>
#include <matmesh/mat_io.hpp>
#include <matmesh/mat_sample.hpp>

#include "svg_picture.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <stdexcept>

namespace matmesh::io {
namespace {

using svg::escapeXml;
using svg::Frame;
using svg::num;

using nlohmann::json;

Arc toArc(const MatElement& e) { return Arc{e.center, e.radius, e.start, e.end, e.ccw}; }

void requireNoError(const std::vector<MedialAxis>& domains) {
  for (size_t d = 0; d < domains.size(); ++d) {
    if (!domains[d].error.empty()) {
      throw std::invalid_argument("medial axis of domain " + std::to_string(d) + " has an error: " +
                                  domains[d].error);
    }
  }
}

double sampleTolerance(const MedialAxis& m) { return kMatSampleTolerance * boundingBox(m).diagonal(); }

const char* elementName(MatElement::Kind k) {
  switch (k) {
    case MatElement::Kind::Line: return "line";
    case MatElement::Kind::Arc: return "arc";
    case MatElement::Kind::ReflexVertex: return "reflex_vertex";
  }
  return "?";
}

// snake_case, as JSON keys and values are elsewhere in the project (mat.hpp's kindName uses hyphens).
const char* jsonName(BranchPoint::Kind k) {
  switch (k) {
    case BranchPoint::Kind::Initial: return "initial";
    case BranchPoint::Kind::Intermediate: return "intermediate";
    case BranchPoint::Kind::Final: return "final";
    case BranchPoint::Kind::ConvexVertex: return "convex_vertex";
    case BranchPoint::Kind::BoundaryVertex: return "boundary_vertex";
  }
  return "?";
}

// A JSON text as nlohmann::json's compact dump() writes it, streamed: no tree is built. Keys come in the
// order the caller writes them, which must be the sorted order json's std::map gives; numbers are written
// by json's own Grisu2 (detail::to_chars), so the bytes are those of the DOM's dump. Text goes to `out`
// in chunks of about 1 MiB.
class JsonStream {
 public:
  explicit JsonStream(std::ostream& out) : out_(out) { buf_.reserve(kChunk + 4096); }
  JsonStream(const JsonStream&) = delete;
  JsonStream& operator=(const JsonStream&) = delete;

  void open(char bracket) {
    separate();
    buf_ += bracket;
    first_ = true;
  }
  void close(char bracket) {
    buf_ += bracket;
    first_ = false;
    if (buf_.size() >= kChunk) flush();
  }
  void key(std::string_view k) {
    separate();
    buf_ += '"';
    buf_ += k;
    buf_ += "\":";
    first_ = true;
  }
  void value(double v) {
    separate();
    if (!std::isfinite(v)) {
      buf_ += "null";
      return;
    }
    char text[64];
    buf_.append(text, nlohmann::detail::to_chars(text, text + sizeof text, v));
  }
  void value(int v) {
    separate();
    char text[16];
    buf_.append(text, std::to_chars(text, text + sizeof text, v).ptr);
  }
  void value(bool v) {
    separate();
    buf_ += v ? "true" : "false";
  }
  /// A name of the format (ASCII, nothing to escape).
  void name(const char* s) {
    separate();
    buf_ += '"';
    buf_ += s;
    buf_ += '"';
  }
  /// Any string, escaped as json escapes it (and rejected as json rejects invalid UTF-8).
  void text(const std::string& s) {
    separate();
    buf_ += json(s).dump();
  }
  void point(Vec2 p) {
    open('[');
    value(p.x);
    value(p.y);
    close(']');
  }
  template <class Ids>
  void shifted(const Ids& ids, int offset) {
    open('[');
    for (int i : ids) value(i + offset);
    close(']');
  }
  /// The closing newline (the document is one line), and everything still buffered to the stream.
  void finish() {
    buf_ += '\n';
    flush();
  }

 private:
  void flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }
  static constexpr size_t kChunk = size_t{1} << 20;
  void separate() {
    if (!first_) buf_ += ',';
    first_ = false;
  }
  std::ostream& out_;
  std::string buf_;
  bool first_ = true;  // no comma before the next key or value
};

// A branch's first and last samples (sampleBranch's, without the ones between): its branch points, or
// for a closed branch the curve at t0 and t1.
std::array<glm::dvec3, 2> branchEnds(const MedialAxis& m, int branch) {
  const MaBranch& b = m.branches[branch];
  auto end = [&](int point, double t) {
    if (point < 0) {
      const Vec2 p = b.at(t);
      return glm::dvec3{p.x, p.y, b.radius(t)};
    }
    const BranchPoint& bp = m.branch_points[point];
    return glm::dvec3{bp.position.x, bp.position.y, bp.h};
  };
  return {end(b.start, b.t0), end(b.end, b.t1)};
}

// ---- SVG ----




using Rgb = std::array<double, 3>;  // components in [0, 1]

std::string hex(const Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(std::lround(255 * std::clamp(c[0], 0.0, 1.0))),
                static_cast<int>(std::lround(255 * std::clamp(c[1], 0.0, 1.0))),
                static_cast<int>(std::lround(255 * std::clamp(c[2], 0.0, 1.0))));
  return buf;
}

// hue in degrees, saturation and lightness in [0, 1].
Rgb hsl(double hue, double s, double l) {
  const double c = (1 - std::abs(2 * l - 1)) * s;
  const double hp = std::fmod(hue, 360.0) / 60.0;
  const double x = c * (1 - std::abs(std::fmod(hp, 2.0) - 1));
  const std::array<Rgb, 6> table{{{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}}};
  const Rgb& rgb = table[std::clamp(static_cast<int>(hp), 0, 5)];
  const double m = l - c / 2;
  return {rgb[0] + m, rgb[1] + m, rgb[2] + m};
}

// The radius ramp, u in [0, 1]: blue (small r) through light grey to red (large r), visible on white.
Rgb ramp(double u) {
  constexpr Rgb lo{59 / 255.0, 76 / 255.0, 192 / 255.0}, mid{200 / 255.0, 200 / 255.0, 200 / 255.0},
      hi{180 / 255.0, 4 / 255.0, 38 / 255.0};
  u = std::clamp(u, 0.0, 1.0);
  const Rgb& a = u < 0.5 ? lo : mid;
  const Rgb& b = u < 0.5 ? mid : hi;
  const double s = u < 0.5 ? 2 * u : 2 * u - 1;
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])};
}

// A distinct light colour per Voronoi region: hues a golden angle apart.
std::string regionColour(int element) { return hex(hsl(std::fmod(element * 137.508, 360.0), 0.7, 0.6)); }

struct KindStyle {
  BranchPoint::Kind kind;
  const char* label;
  const char* fill;
};

constexpr std::array<KindStyle, 5> kKindStyles{{
    // The viewer's colours and shapes (viewer/scene/color.hpp): one legend for both.
    {BranchPoint::Kind::Initial, "initial", "#aa6eff"},
    {BranchPoint::Kind::Intermediate, "intermediate", "#ff5aaa"},
    {BranchPoint::Kind::Final, "final", "#e62828"},
    {BranchPoint::Kind::ConvexVertex, "convex vertex", "#000000"},
    {BranchPoint::Kind::BoundaryVertex, "boundary vertex", "none"},
}};

// A marker of size s centred at c (SVG coordinates, y already flipped): diamond, square, circle,
// triangle or ring by kind.
std::string marker(BranchPoint::Kind k, Vec2 c, double s, double stroke) {
  const KindStyle& st = kKindStyles[static_cast<int>(k)];
  const std::string paint = std::string(" fill=\"") + st.fill + "\" stroke=\"" +
                            (k == BranchPoint::Kind::BoundaryVertex ? "#555555" : "#ffffff") +
                            "\" stroke-width=\"" +
                            num(k == BranchPoint::Kind::BoundaryVertex ? 3 * stroke : stroke) + "\"";
  auto pt = [](double x, double y) { return num(x) + "," + num(y); };
  switch (k) {
    case BranchPoint::Kind::Final:
    case BranchPoint::Kind::BoundaryVertex:
      return "<circle cx=\"" + num(c.x) + "\" cy=\"" + num(c.y) + "\" r=\"" + num(s) + "\"" + paint + "/>";
    case BranchPoint::Kind::Intermediate:
      return "<rect x=\"" + num(c.x - s) + "\" y=\"" + num(c.y - s) + "\" width=\"" + num(2 * s) +
             "\" height=\"" + num(2 * s) + "\"" + paint + "/>";
    case BranchPoint::Kind::Initial:
      return "<polygon points=\"" + pt(c.x, c.y - 1.3 * s) + " " + pt(c.x + 1.3 * s, c.y) + " " +
             pt(c.x, c.y + 1.3 * s) + " " + pt(c.x - 1.3 * s, c.y) + "\"" + paint + "/>";
    case BranchPoint::Kind::ConvexVertex:
      return "<polygon points=\"" + pt(c.x, c.y - 1.2 * s) + " " + pt(c.x + 1.1 * s, c.y + 0.8 * s) + " " +
             pt(c.x - 1.1 * s, c.y + 0.8 * s) + "\"" + paint + "/>";
  }
  return "";
}

// The boundary loops of one domain as one path: lines, and arcs as SVG arcs (a full circle in halves).
std::string boundaryPath(const MedialAxis& m, const Frame& f) {
  std::string d;
  int loop = -1;
  for (const auto& e : m.elements) {
    if (e.kind == MatElement::Kind::ReflexVertex) continue;
    if (e.loop != loop) {
      if (loop >= 0) d += "Z";
      d += "M" + f.xy(e.start);
      loop = e.loop;
    }
    if (e.kind == MatElement::Kind::Line) {
      d += "L" + f.xy(e.end);
      continue;
    }
    const Arc a = toArc(e);
    // The flip keeps the picture's sense: counter-clockwise stays so, which is SVG's negative sweep.
    const std::string head = "A" + num(e.radius * f.scale) + "," + num(e.radius * f.scale) + " 0 ";
    const std::string sweep = e.ccw ? "0 " : "1 ";
    if (a.isFullCircle()) {
      d += head + "0," + sweep + f.xy(a.at(0.5)) + head + "0," + sweep + f.xy(e.end);
    } else {
      d += head + (std::abs(a.sweep()) > kPi ? "1," : "0,") + sweep + f.xy(e.end);
    }
  }
  if (loop >= 0) d += "Z";
  return d;
}

std::string polylinePoints(const std::vector<glm::dvec3>& s, const Frame& f) {
  std::string pts;
  for (const auto& p : s) pts += (pts.empty() ? "" : " ") + f.xy({p.x, p.y});
  return pts;
}

}  // namespace

void writeMatJson(std::ostream& out, const std::vector<MedialAxis>& domains, const std::string& file,
                  double threshold_angle_deg, MatSamples samples) {
  requireNoError(domains);
  const int n = static_cast<int>(domains.size());
  // Where each domain's indices start in the global numbering.
  std::vector<int> e0(n + 1, 0), p0(n + 1, 0), b0(n + 1, 0);
  for (int d = 0; d < n; ++d) {
    e0[d + 1] = e0[d] + static_cast<int>(domains[d].elements.size());
    p0[d + 1] = p0[d] + static_cast<int>(domains[d].branch_points.size());
    b0[d + 1] = b0[d] + static_cast<int>(domains[d].branches.size());
  }
  JsonStream w(out);
  // Every object's keys in sorted order (see JsonStream).
  w.open('{');
  w.key("branch_points");
  w.open('[');
  for (int d = 0; d < n; ++d) {
    for (const BranchPoint& p : domains[d].branch_points) {
      w.open('{');
      w.key("branches");
      w.shifted(p.branches, b0[d]);
      w.key("domain");
      w.value(d);
      w.key("elements");
      w.shifted(p.elements, e0[d]);
      w.key("h");
      w.value(p.h);
      w.key("kind");
      w.name(jsonName(p.kind));
      w.key("x");
      w.value(p.position.x);
      w.key("y");
      w.value(p.position.y);
      w.close('}');
    }
  }
  w.close(']');
  w.key("branches");
  w.open('[');
  for (int d = 0; d < n; ++d) {
    const MedialAxis& m = domains[d];
    const double tol = sampleTolerance(m);
    for (int i = 0; i < static_cast<int>(m.branches.size()); ++i) {
      const MaBranch& b = m.branches[i];
      w.open('{');
      w.key("curve");
      w.name(kindName(b.curve.kind));
      w.key("domain");
      w.value(d);
      w.key("elements");
      w.open('[');
      w.value(b.element_a + e0[d]);
      w.value(b.element_b + e0[d]);
      w.close(']');
      w.key("end");
      w.value(b.end < 0 ? -1 : b.end + p0[d]);
      if (samples != MatSamples::None) {
        w.key("samples");
        w.open('[');
        auto sample = [&](const glm::dvec3& s) {
          w.open('[');
          w.value(s.x);
          w.value(s.y);
          w.value(s.z);
          w.close(']');
        };
        if (samples == MatSamples::Ends) {
          for (const auto& s : branchEnds(m, i)) sample(s);
        } else {
          for (const auto& s : sampleBranch(m, i, tol)) sample(s);
        }
        w.close(']');
      }
      w.key("start");
      w.value(b.start < 0 ? -1 : b.start + p0[d]);
      w.key("voronoi_edge");
      w.value(b.voronoi_edge);
      w.close('}');
    }
  }
  w.close(']');
  w.key("elements");
  w.open('[');
  for (int d = 0; d < n; ++d) {
    for (const MatElement& e : domains[d].elements) {
      const bool arc = e.kind == MatElement::Kind::Arc;
      w.open('{');
      if (arc) {
        w.key("ccw");
        w.value(e.ccw);
        w.key("center");
        w.point(e.center);
      }
      w.key("domain");
      w.value(d);
      w.key("element");
      w.value(e.element);
      w.key("end");
      w.point(e.end);
      w.key("kind");
      w.name(elementName(e.kind));
      w.key("loop");
      w.value(e.loop);
      if (arc) {
        w.key("radius");
        w.value(e.radius);
      }
      w.key("start");
      w.point(e.start);
      w.close('}');
    }
  }
  w.close(']');
  w.key("file");
  w.text(file);
  w.key("format");
  w.name("matmesh-mat");
  w.key("regions");
  w.open('[');
  for (int d = 0; d < n; ++d) {
    const MedialAxis& m = domains[d];
    const double tol = sampleTolerance(m);
    for (int r = 0; r < static_cast<int>(m.regions.size()); ++r) {
      w.open('{');
      w.key("boundary");
      w.open('[');
      for (Vec2 p : sampleRegion(m, r, tol)) w.point(p);
      w.close(']');
      w.key("domain");
      w.value(d);
      w.key("element");
      w.value(m.regions[r].element + e0[d]);
      w.close('}');
    }
  }
  w.close(']');
  // One grass fire over the whole drawing: the domains' offset stages in ascending h.
  struct Stage {
    int domain;
    const OffsetStage* stage;
  };
  std::vector<Stage> stages;
  for (int d = 0; d < n; ++d) {
    for (const OffsetStage& s : domains[d].stages) stages.push_back({d, &s});
  }
  std::stable_sort(stages.begin(), stages.end(),
                   [](const Stage& a, const Stage& b) { return a.stage->h < b.stage->h; });
  w.key("stages");
  w.open('[');
  for (const Stage& s : stages) {
    w.open('{');
    w.key("branch_points");
    w.shifted(s.stage->branch_points, p0[s.domain]);
    w.key("domain");
    w.value(s.domain);
    w.key("h");
    w.value(s.stage->h);
    w.close('}');
  }
  w.close(']');
  w.key("threshold_angle");
  w.value(threshold_angle_deg);
  w.key("version");
  w.value(1);
  w.close('}');
  w.finish();
}

json matToJson(const std::vector<MedialAxis>& domains, const std::string& file, double threshold_angle_deg) {
  std::ostringstream text;
  writeMatJson(text, domains, file, threshold_angle_deg, MatSamples::Full);
  return json::parse(text.str());
}

std::string matToSvg(const std::vector<MedialAxis>& domains, const std::string& title) {
  requireNoError(domains);
  Box box;
  for (const auto& m : domains) box.add(boundingBox(m));
  if (box.empty()) box.add(Vec2{0.0, 0.0});
  // Every length of the picture is relative to the diagonal (1000 units), so any scale looks the same.
  constexpr double kDiag = 1000.0;
  const Frame f{box.min, box.max.y, box.diagonal() > 0 ? kDiag / box.diagonal() : 1.0, 0.04 * kDiag};
  const double font = 0.026 * kDiag, row = 1.6 * font, mark = 0.011 * kDiag;
  const double w_boundary = 0.004 * kDiag, w_branch = 0.0045 * kDiag, w_edge = 0.0015 * kDiag;
  const double bar_h = 0.3 * kDiag, bar_w = 0.03 * kDiag, legend_w = 0.36 * kDiag;
  const double legend_h = row + bar_h + 8.5 * row;
  const std::string dashes = num(0.008 * kDiag) + " " + num(0.005 * kDiag);

  // r over the MA branches, for the ramp.
  double r_lo = std::numeric_limits<double>::infinity(), r_hi = -r_lo;
  std::vector<std::vector<std::vector<glm::dvec3>>> samples(domains.size());
  for (size_t d = 0; d < domains.size(); ++d) {
    const double tol = sampleTolerance(domains[d]);
    for (int i = 0; i < static_cast<int>(domains[d].branches.size()); ++i) {
      samples[d].push_back(sampleBranch(domains[d], i, tol));
      if (domains[d].branches[i].voronoi_edge) continue;
      for (const auto& s : samples[d].back()) {
        r_lo = std::min(r_lo, s.z);
        r_hi = std::max(r_hi, s.z);
      }
    }
  }
  if (!(r_lo <= r_hi)) r_lo = r_hi = 0.0;
  auto rampAt = [&](double r) { return ramp(r_hi > r_lo ? (r - r_lo) / (r_hi - r_lo) : 0.5); };

  const double width = box.size().x * f.scale + 2 * f.pad + legend_w;
  const double height = std::max(box.size().y * f.scale, legend_h) + 2 * f.pad;
  const double px = 800.0 / std::max(width, height);
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + num(width) + " " + num(height) +
       "\" width=\"" + num(width * px) + "\" height=\"" + num(height * px) + "\">\n";
  s += "<title>" + escapeXml(title) + "</title>\n";
  s += "<rect width=\"" + num(width) + "\" height=\"" + num(height) + "\" fill=\"#ffffff\"/>\n";

  // Gradients: the legend's colour bar and one per MA branch, along its chord, through its samples.
  s += "<defs>\n<linearGradient id=\"radius-ramp\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (int k = 0; k <= 8; ++k)
    s += "<stop offset=\"" + num(k / 8.0) + "\" stop-color=\"" + hex(ramp(k / 8.0)) + "\"/>";
  s += "</linearGradient>\n";
  auto graded = [&](size_t d, size_t i) {
    const auto& sm = samples[d][i];
    return !domains[d].branches[i].voronoi_edge &&
           distance(Vec2{sm.front().x, sm.front().y}, Vec2{sm.back().x, sm.back().y}) > domains[d].tolerance;
  };
  for (size_t d = 0; d < domains.size(); ++d) {
    for (size_t i = 0; i < samples[d].size(); ++i) {
      if (!graded(d, i)) continue;
      const auto& sm = samples[d][i];
      const Vec2 a = f.map({sm.front().x, sm.front().y}), b = f.map({sm.back().x, sm.back().y});
      s += "<linearGradient id=\"r-" + std::to_string(d) + "-" + std::to_string(i) +
           "\" gradientUnits=\"userSpaceOnUse\" x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" +
           num(b.x) + "\" y2=\"" + num(b.y) + "\">";
      const int n = static_cast<int>(sm.size()), stops = std::min(n, 9);
      double last = 0.0;
      for (int k = 0; k < stops; ++k) {
        const auto& p = sm[k * (n - 1) / (stops - 1)];
        // Stop offsets must not decrease: the projection onto the chord, kept monotone.
        const Vec2 q = f.map({p.x, p.y});
        last = std::max(last, std::clamp(dot(q - a, b - a) / dot(b - a, b - a), 0.0, 1.0));
        s += "<stop offset=\"" + num(last) + "\" stop-color=\"" + hex(rampAt(p.z)) + "\"/>";
      }
      s += "</linearGradient>\n";
    }
  }
  s += "</defs>\n";

  s += "<g id=\"voronoi-regions\" stroke=\"none\" fill-opacity=\"0.22\">\n";
  int e0 = 0;
  for (const auto& m : domains) {
    const double tol = sampleTolerance(m);
    for (int r = 0; r < static_cast<int>(m.regions.size()); ++r) {
      std::string pts;
      for (Vec2 p : sampleRegion(m, r, tol)) pts += (pts.empty() ? "" : " ") + f.xy(p);
      s += "<polygon data-element=\"" + std::to_string(m.regions[r].element + e0) + "\" fill=\"" +
           regionColour(m.regions[r].element + e0) + "\" points=\"" + pts + "\"/>\n";
    }
    e0 += static_cast<int>(m.elements.size());
  }
  s += "</g>\n";

  s += "<g id=\"boundary\" fill=\"none\" stroke=\"#000000\" stroke-width=\"" + num(w_boundary) +
       "\" stroke-linejoin=\"round\">\n";
  for (const auto& m : domains) s += "<path d=\"" + boundaryPath(m, f) + "\"/>\n";
  s += "</g>\n";

  s += "<g id=\"voronoi-edges\" fill=\"none\" stroke=\"#888888\" stroke-width=\"" + num(w_edge) +
       "\" stroke-dasharray=\"" + dashes + "\">\n";
  int b0 = 0;
  for (size_t d = 0; d < domains.size(); ++d) {
    for (size_t i = 0; i < samples[d].size(); ++i) {
      if (!domains[d].branches[i].voronoi_edge) continue;
      s += "<polyline data-branch=\"" + std::to_string(b0 + i) + "\" points=\"" +
           polylinePoints(samples[d][i], f) + "\"/>\n";
    }
    b0 += static_cast<int>(samples[d].size());
  }
  s += "</g>\n";

  s += "<g id=\"ma-branches\" fill=\"none\" stroke-width=\"" + num(w_branch) +
       "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  b0 = 0;
  for (size_t d = 0; d < domains.size(); ++d) {
    for (size_t i = 0; i < samples[d].size(); ++i) {
      if (domains[d].branches[i].voronoi_edge) continue;
      const auto& sm = samples[d][i];
      const std::string stroke = graded(d, i) ? "url(#r-" + std::to_string(d) + "-" + std::to_string(i) + ")"
                                              : hex(rampAt(0.5 * (sm.front().z + sm.back().z)));
      s += "<polyline data-branch=\"" + std::to_string(b0 + i) + "\" stroke=\"" + stroke + "\" points=\"" +
           polylinePoints(sm, f) + "\"/>\n";
    }
    b0 += static_cast<int>(samples[d].size());
  }
  s += "</g>\n";

  // Markers shrink when there are many, so that they do not hide the branches.
  size_t point_count = 0;
  for (const auto& m : domains) point_count += m.branch_points.size();
  const double point_mark = mark * std::clamp(std::sqrt(100.0 / std::max<size_t>(point_count, 1)), 0.25, 1.0);
  s += "<g id=\"branch-points\">\n";
  int p0 = 0;
  for (const auto& m : domains) {
    for (size_t i = 0; i < m.branch_points.size(); ++i) {
      const BranchPoint& p = m.branch_points[i];
      std::string mk = marker(p.kind, f.map(p.position), point_mark, 0.25 * w_boundary);
      mk.insert(mk.find(' '), " data-branch-point=\"" + std::to_string(p0 + i) + "\"");
      s += mk + "\n";
    }
    p0 += static_cast<int>(m.branch_points.size());
  }
  s += "</g>\n";

  // Legend, right of the shape: the radius colour bar, then the line styles and the branch point kinds.
  const double lx = box.size().x * f.scale + f.pad + 0.06 * kDiag, text_x = lx + 2.2 * mark + 0.5 * font;
  double ly = f.pad;
  auto text = [&](double x, double y, const std::string& t) {
    return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(font) +
           "\" font-family=\"sans-serif\" dominant-baseline=\"middle\">" + escapeXml(t) + "</text>\n";
  };
  char lo_text[32], hi_text[32];
  std::snprintf(lo_text, sizeof lo_text, "%.4g", r_lo);
  std::snprintf(hi_text, sizeof hi_text, "%.4g", r_hi);
  s += "<g id=\"legend\">\n";
  s += text(lx, ly + 0.5 * font, "radius function r");
  ly += row;
  s += "<rect x=\"" + num(lx) + "\" y=\"" + num(ly) + "\" width=\"" + num(bar_w) + "\" height=\"" +
       num(bar_h) + "\" fill=\"url(#radius-ramp)\" stroke=\"#000000\" stroke-width=\"" +
       num(0.25 * w_boundary) + "\"/>\n";
  s += text(lx + bar_w + 0.5 * font, ly + 0.5 * font, hi_text);
  s += text(lx + bar_w + 0.5 * font, ly + bar_h - 0.5 * font, lo_text);
  ly += bar_h + row;
  auto sampleLine = [&](const std::string& style, const std::string& label) {
    s += "<line x1=\"" + num(lx) + "\" y1=\"" + num(ly) + "\" x2=\"" + num(lx + 2.2 * mark) + "\" y2=\"" +
         num(ly) + "\" " + style + "/>\n" + text(text_x, ly, label);
    ly += row;
  };
  sampleLine("stroke=\"#000000\" stroke-width=\"" + num(w_boundary) + "\"", "boundary");
  sampleLine("stroke=\"" + hex(ramp(0.75)) + "\" stroke-width=\"" + num(w_branch) + "\"", "MA branch");
  sampleLine("stroke=\"#888888\" stroke-width=\"" + num(w_edge) + "\" stroke-dasharray=\"" + dashes + "\"",
             "Voronoi edge");
  for (const auto& k : kKindStyles) {
    s += marker(k.kind, {lx + 1.1 * mark, ly}, mark, 0.25 * w_boundary) + "\n" + text(text_x, ly, k.label);
    ly += row;
  }
  s += "</g>\n</svg>\n";
  return s;
}

void writeFile(const std::string& path, const std::string& text) {
  writeStreamedFile(path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

void writeStreamedFile(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temp = path + ".part";
  auto removeTemp = [&] {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
  };
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    try {
      if (out) write(out);
    } catch (...) {
      out.close();
      removeTemp();
      throw;
    }
    if (!out || !out.flush()) {
      out.close();
      removeTemp();
      throw Error(path + ": cannot write the file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    removeTemp();
    throw Error(path + ": cannot write the file: " + ec.message());
  }
}

}  // namespace matmesh::io
