// Triangle's .poly format (Shewchuk): vertices, segments, holes. Loops are rebuilt from the segments;
// as in Triangle, everything enclosed by segments is material except the faces that contain a hole
// point, and loops with material on both sides (interior constraint segments) are dropped with a
// warning, since a Shape has no interior constraints.
#include <matmesh/io.hpp>

#include "../geometry/segment_sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

namespace matmesh::io {
namespace {

// The file as numbered lines of numeric tokens, comments (#) and blank lines skipped.
struct Tokens {
  const std::string& name;
  std::vector<std::pair<int, std::vector<std::string_view>>> lines;
  size_t next = 0;

  Tokens(std::string_view text, const std::string& n) : name(n) {
    lines.reserve(std::count(text.begin(), text.end(), '\n') + 1);
    int number = 0;
    size_t pos = 0;
    while (pos <= text.size()) {
      size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(pos, end - pos);
      ++number;
      if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      std::vector<std::string_view> words;
      size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        size_t j = i;
        while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
        if (j > i) words.push_back(line.substr(i, j - i));
        i = j;
      }
      if (!words.empty()) lines.emplace_back(number, std::move(words));
      pos = end + 1;
    }
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw Error(name + ": " + what + " at line " + std::to_string(line));
  }

  const std::vector<std::string_view>& line(const char* what, int& number) {
    if (next >= lines.size()) fail(lines.empty() ? 1 : lines.back().first + 1, std::string("missing ") + what + " (file ends)");
    number = lines[next].first;
    return lines[next++].second;
  }

  double number(std::string_view w, int line) const {
    double v = 0;
    const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size()) fail(line, "'" + std::string(w) + "' is not a number");
    if (!std::isfinite(v)) fail(line, "number '" + std::string(w) + "' is not finite");
    return v;
  }

  long integer(std::string_view w, int line) const {
    long v = 0;
    const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size()) fail(line, "'" + std::string(w) + "' is not an integer");
    return v;
  }
};

}  // namespace

Drawing readPoly(std::string_view text, const std::string& name, const Tolerances& tol) {
  Tokens t(text, name);
  int ln = 0;
  const auto& head = t.line("the vertex header", ln);
  const long nv = t.integer(head[0], ln);
  if (head.size() >= 2 && t.integer(head[1], ln) != 2) t.fail(ln, "only two-dimensional .poly files are supported");
  const long attrs = head.size() >= 3 ? t.integer(head[2], ln) : 0;
  const long markers = head.size() >= 4 ? t.integer(head[3], ln) : 0;
  if (nv == 0) t.fail(ln, "vertices in a separate .node file are not supported: put them in the .poly file");
  if (nv < 0 || attrs < 0 || markers < 0 || nv > 100'000'000) t.fail(ln, "bad vertex header");
  if (static_cast<size_t>(nv) > t.lines.size()) t.fail(ln, "the header announces more vertices than the file holds");

  std::map<long, Vec2> vertex;
  for (long i = 0; i < nv; ++i) {
    const auto& w = t.line("a vertex", ln);
    if (w.size() < 3) t.fail(ln, "a vertex needs an index, x and y");
    const long id = t.integer(w[0], ln);
    if (!vertex.emplace(id, Vec2{t.number(w[1], ln), t.number(w[2], ln)}).second)
      t.fail(ln, "vertex " + std::to_string(id) + " is defined twice");
  }
  const auto& shead = t.line("the segment header", ln);
  const long ns = t.integer(shead[0], ln);
  if (ns < 0 || static_cast<size_t>(ns) > t.lines.size()) t.fail(ln, "bad segment count");
  if (ns == 0) t.fail(ln, "the file has no segments, so it bounds no region");
  std::vector<Element> segments;
  std::vector<std::string> origins;
  for (long i = 0; i < ns; ++i) {
    const auto& w = t.line("a segment", ln);
    if (w.size() < 3) t.fail(ln, "a segment needs an index and two vertex indices");
    const long a = t.integer(w[1], ln), b = t.integer(w[2], ln);
    auto ia = vertex.find(a), ib = vertex.find(b);
    if (ia == vertex.end() || ib == vertex.end())
      t.fail(ln, "segment refers to vertex " + std::to_string(ia == vertex.end() ? a : b) + ", which does not exist");
    segments.push_back(Line{ia->second, ib->second});
    origins.push_back("segment at line " + std::to_string(ln));
  }
  std::vector<Vec2> hole_points;
  if (t.next < t.lines.size()) {
    const auto& hhead = t.line("the hole header", ln);
    const long nh = t.integer(hhead[0], ln);
    if (nh < 0 || static_cast<size_t>(nh) > t.lines.size()) t.fail(ln, "bad hole count");
    for (long i = 0; i < nh; ++i) {
      const auto& w = t.line("a hole", ln);
      if (w.size() < 3) t.fail(ln, "a hole needs an index, x and y");
      hole_points.push_back({t.number(w[1], ln), t.number(w[2], ln)});
    }
  }

  Box box;
  for (const auto& [id, p] : vertex) box.add(p);
  Drawing d;
  std::vector<Loop> loops =
      chainLoops(std::move(segments), tol.gap * box.diagonal(), name, &origins, &d.warnings);

  // Faces of the nesting tree: face k is inside loop k and outside its children. The innermost loop
  // around a hole point marks its face void; a loop stays only where material differs across it.
  // The nesting is one sweep over the segments: a winding-number test of every loop for each loop and
  // hole point took 43 s for the 101 × 101 plate of 10,000 16-gon holes. Where segments cross, the
  // nesting is undefined: every loop is kept, and validating them says where they cross.
  const size_t n = loops.size();
  std::vector<std::vector<Vec2>> polygons(n);
  for (size_t i = 0; i < n; ++i) {
    for (const auto& e : loops[i].elements) polygons[i].push_back(startPoint(e));
  }
  std::vector<int> parent, face;
  if (!nestPolygons(polygons, hole_points, parent, face)) {
    d.loops = std::move(loops);
    d.fill_rule = FillRule::EvenOdd;
    return d;
  }
  std::vector<bool> material(n, true);
  for (int f : face)
    if (f >= 0) material[f] = false;
  std::vector<Loop> kept;
  size_t dropped = 0;
  for (size_t i = 0; i < n; ++i) {
    const bool outside = parent[i] >= 0 && material[parent[i]];
    if (material[i] != outside) kept.push_back(std::move(loops[i]));
    else ++dropped;
  }
  if (dropped > 0)
    d.warnings.push_back("ignored " + std::to_string(dropped) +
                         " loop(s) of segments with material on both sides (interior constraints)");
  d.loops = std::move(kept);
  d.fill_rule = FillRule::EvenOdd;
  return d;
}

}  // namespace matmesh::io
