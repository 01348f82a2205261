// The mesh benchmark's shared pieces (mesh_peer.hpp): a reader of Triangle's .poly that only tokenises
// (the peers get the file's segments as they are, with none of io::load's tidying and validation, which
// are our pipeline's own cost), the loops and hole seeds built from it, the peers' command line and the
// figures line, which measures every mesher's triangles with matmesh::meshQuality.
#include "mesh_peer.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <matmesh/mesh.hpp>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace matmesh::bench {
namespace {

// The file's non-blank lines, comments (#) removed, split into words; keeps the line numbers for errors.
class Lines {
 public:
  Lines(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    text_ = s.str();
  }

  // The next non-blank line's words, or false at the end of the file.
  bool next(std::vector<std::string_view>& words) {
    words.clear();
    while (pos_ < text_.size()) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view line(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      ++number_;
      if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        size_t j = i;
        while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
        if (j > i) words.push_back(line.substr(i, j - i));
        i = j;
      }
      if (!words.empty()) return true;
    }
    return false;
  }

  void need(std::vector<std::string_view>& words, size_t count, const char* what) {
    if (!next(words)) fail(std::string("missing ") + what + " (the file ends)");
    if (words.size() < count) fail(std::string("too few numbers in ") + what);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": " + what + ", at line " + std::to_string(number_));
  }

  long integer(std::string_view w) const {
    long v = 0;
    const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size()) fail("'" + std::string(w) + "' is not an integer");
    return v;
  }

  double number(std::string_view w) const {
    // strtod on a copy: GCC 12's from_chars for double is there, but a copy keeps this independent of it.
    const std::string s(w);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) fail("'" + s + "' is not a finite number");
    return v;
  }

 private:
  std::string path_, text_;
  size_t pos_ = 0;
  int number_ = 0;
};

double signedArea(const std::vector<Vec2>& points, const std::vector<int>& loop) {
  double a = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    a += cross(points[loop[i]], points[loop[(i + 1) % loop.size()]]);
  }
  return 0.5 * a;
}

}  // namespace

PolyFile readPolyFile(const std::string& path) {
  Lines lines(path);
  std::vector<std::string_view> w;
  lines.need(w, 1, "the vertex header");
  const long nv = lines.integer(w[0]);
  if (nv <= 0) lines.fail("vertices in a separate .node file are not supported");
  PolyFile poly;
  poly.points.reserve(static_cast<size_t>(nv));
  std::unordered_map<long, int> index;
  index.reserve(static_cast<size_t>(nv));
  for (long i = 0; i < nv; ++i) {
    lines.need(w, 3, "a vertex");
    if (!index.emplace(lines.integer(w[0]), static_cast<int>(i)).second) lines.fail("a vertex defined twice");
    poly.points.push_back({lines.number(w[1]), lines.number(w[2])});
  }
  lines.need(w, 1, "the segment header");
  const long ns = lines.integer(w[0]);
  poly.segments.reserve(static_cast<size_t>(std::max(0L, ns)));
  for (long i = 0; i < ns; ++i) {
    lines.need(w, 3, "a segment");
    const auto a = index.find(lines.integer(w[1])), b = index.find(lines.integer(w[2]));
    if (a == index.end() || b == index.end()) lines.fail("a segment names a vertex that does not exist");
    poly.segments.push_back({a->second, b->second});
  }
  if (lines.next(w)) {
    const long nh = lines.integer(w[0]);
    for (long i = 0; i < nh; ++i) {
      lines.need(w, 3, "a hole");
      poly.holes.push_back({lines.number(w[1]), lines.number(w[2])});
    }
  }
  return poly;
}

std::vector<std::vector<int>> polyLoops(const PolyFile& poly) {
  // Two segment slots per point; a loop is walked by leaving each point through the segment it did not
  // arrive by, so the file's segment directions do not matter.
  const size_t n = poly.points.size();
  std::vector<std::array<int, 2>> at(n, {-1, -1});
  for (size_t s = 0; s < poly.segments.size(); ++s) {
    for (int p : poly.segments[s]) {
      auto& slot = at[p];
      if (slot[0] < 0) {
        slot[0] = static_cast<int>(s);
      } else if (slot[1] < 0) {
        slot[1] = static_cast<int>(s);
      } else {
        throw std::runtime_error("point " + std::to_string(p) + " is on more than two segments");
      }
    }
  }
  std::vector<char> used(poly.segments.size(), 0);
  std::vector<std::vector<int>> loops;
  for (size_t s0 = 0; s0 < poly.segments.size(); ++s0) {
    if (used[s0]) continue;
    std::vector<int> loop;
    const int start = poly.segments[s0][0];
    int p = start, s = static_cast<int>(s0);
    do {
      used[s] = 1;
      loop.push_back(p);
      const auto& seg = poly.segments[s];
      p = seg[0] == p ? seg[1] : seg[0];
      const auto& slot = at[p];
      if (slot[1] < 0) throw std::runtime_error("point " + std::to_string(p) + " is on one segment only");
      s = slot[0] == s ? slot[1] : slot[0];
    } while (p != start);
    loops.push_back(std::move(loop));
  }
  return loops;
}

Vec2 pointInside(const std::vector<Vec2>& points, const std::vector<int>& loop) {
  // A horizontal line through the middle of the tallest edge's y-range. The half-open rule (a.y <= y) !=
  // (b.y <= y) counts a vertex on the line once or not at all, so the sorted crossings alternate in, out.
  size_t best = 0;
  double tallest = -1;
  for (size_t i = 0; i < loop.size(); ++i) {
    const double h = std::abs(points[loop[(i + 1) % loop.size()]].y - points[loop[i]].y);
    if (h > tallest) tallest = h, best = i;
  }
  const double y = 0.5 * (points[loop[best]].y + points[loop[(best + 1) % loop.size()]].y);
  std::vector<double> xs;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = points[loop[i]], b = points[loop[(i + 1) % loop.size()]];
    if ((a.y <= y) != (b.y <= y)) xs.push_back(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
  }
  std::sort(xs.begin(), xs.end());
  if (xs.size() < 2) throw std::runtime_error("a loop without an inside");
  return {0.5 * (xs[0] + xs[1]), y};
}

std::vector<Vec2> holeSeeds(const PolyFile& poly, const std::vector<std::vector<int>>& loops) {
  if (!poly.holes.empty() || loops.size() < 2) return poly.holes;
  size_t outer = 0;
  double largest = -1;
  for (size_t k = 0; k < loops.size(); ++k) {
    const double a = std::abs(signedArea(poly.points, loops[k]));
    if (a > largest) largest = a, outer = k;
  }
  std::vector<Vec2> seeds;
  for (size_t k = 0; k < loops.size(); ++k) {
    if (k != outer) seeds.push_back(pointInside(poly.points, loops[k]));
  }
  return seeds;
}

PeerArgs parsePeerArgs(int argc, char** argv, const std::string& description) {
  PeerArgs a;
  CLI::App app(description);
  app.add_option("INPUT", a.input, "Triangle .poly file")->required();
  app.add_option("--max-size", a.max_size, "upper bound on edge length (0: no size input)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e) == 0 ? 0 : 2);
  }
  return a;
}

nlohmann::ordered_json meshFigures(const std::string& mesher, const std::string& file,
                                   std::vector<Vec2> nodes, std::vector<std::array<int, 3>> triangles,
                                   const nlohmann::ordered_json& seconds) {
  // One orientation for all (a Gmsh surface may come out clockwise), so that meshQuality's signed area
  // is the mesh's area; a mesh of both orientations would be folded, which is counted, not hidden.
  size_t clockwise = 0;
  for (const auto& t : triangles)
    clockwise += cross(nodes[t[1]] - nodes[t[0]], nodes[t[2]] - nodes[t[0]]) < 0;
  const size_t inverted = std::min(clockwise, triangles.size() - clockwise);
  if (2 * clockwise > triangles.size()) {
    for (auto& t : triangles) std::swap(t[1], t[2]);
  }
  Mesh m;
  m.nodes = std::move(nodes);
  m.triangles = std::move(triangles);
  const MeshQuality q = meshQuality(m);
  nlohmann::ordered_json j;
  j["mesher"] = mesher;
  j["file"] = file;
  j["triangles"] = q.triangles;
  j["nodes"] = q.nodes;
  j["min_angle_deg"] = q.min_angle_deg;
  j["max_angle_deg"] = q.max_angle_deg;
  j["mean_radius_ratio"] = q.mean_radius_ratio;
  j["min_radius_ratio"] = q.min_radius_ratio;
  j["area"] = q.area;
  j["inverted"] = inverted;
  j["radius_ratio_histogram"] = q.radius_ratio_histogram;
  j["seconds"] = seconds.contains("mesh") ? seconds["mesh"] : nlohmann::ordered_json(nullptr);
  j["stage_seconds"] = seconds;
  return j;
}

}  // namespace matmesh::bench
