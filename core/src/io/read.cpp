// Reading a file by extension, chaining loose elements into loops, and the load pipeline
// (read → tidy: drop zero-length elements, close tiny gaps → validate loops → sort into regions → validate regions).
#include <matmesh/io.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace matmesh::io {
namespace {

std::string fmt(Vec2 p) {
  std::ostringstream s;
  s.precision(10);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

Box drawingBox(const std::vector<Loop>& loops) {
  Box b;
  for (const auto& l : loops) b.add(l.boundingBox());
  return b;
}

// The first error among issues as an io::Error naming the file and, for loose loops, the loop's origin.
void throwFirstError(const std::vector<Issue>& issues, const std::string& name, const std::string& prefix,
                     const std::vector<std::string>& origins) {
  for (const auto& i : issues) {
    if (i.severity != Issue::Severity::Error) continue;
    std::string where = i.message();
    if (i.loose && i.loop >= 0 && static_cast<size_t>(i.loop) < origins.size() && !origins[i.loop].empty())
      where += " (" + origins[i.loop] + ")";
    throw Error(name + ": " + where + prefix);
  }
}

}  // namespace

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  return ss.str();
}

std::vector<Loop> chainLoops(std::vector<Element> elements, double gap, const std::string& name,
                             const std::vector<std::string>* origins) {
  const size_t n = elements.size();
  auto origin = [&](size_t i) {
    return origins && i < origins->size() ? " (" + (*origins)[i] + ")" : std::string();
  };
  // Cluster the 2n end points: points closer than `gap` become one vertex. A hash grid with cells of
  // size `gap` finds candidates in the 3x3 neighbourhood.
  const double cell = gap > 0 ? gap : 1.0;
  struct Key {
    long long x, y;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      // Unsigned arithmetic: wraps instead of overflowing.
      return static_cast<size_t>(static_cast<unsigned long long>(k.x) * 73856093ULL ^
                                 static_cast<unsigned long long>(k.y) * 19349663ULL);
    }
  };
  std::unordered_map<Key, std::vector<int>, KeyHash> grid;
  std::vector<Vec2> vertex_point;
  std::vector<int> end_vertex(2 * n);  // 2i: start of element i, 2i+1: its end
  for (size_t k = 0; k < 2 * n; ++k) {
    const Vec2 p = k % 2 == 0 ? startPoint(elements[k / 2]) : endPoint(elements[k / 2]);
    if (!isFinite(p)) throw Error(name + ": element end point is not finite" + origin(k / 2));
    const double kx = std::floor(p.x / cell), ky = std::floor(p.y / cell);
    if (!(std::abs(kx) < 1e18 && std::abs(ky) < 1e18))
      throw Error(name + ": coordinates too large for the gap tolerance at " + fmt(p) + origin(k / 2));
    const Key key{static_cast<long long>(kx), static_cast<long long>(ky)};
    int found = -1;
    double best = gap;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = grid.find({key.x + dx, key.y + dy});
        if (it == grid.end()) continue;
        for (int v : it->second) {
          const double d = distance(p, vertex_point[v]);
          if (d <= best) best = d, found = v;
        }
      }
    if (found < 0) {
      found = static_cast<int>(vertex_point.size());
      vertex_point.push_back(p);
      grid[key].push_back(found);
    }
    end_vertex[k] = found;
  }
  // Each vertex must join exactly two element ends.
  std::vector<std::vector<int>> ends_at(vertex_point.size());
  for (size_t k = 0; k < 2 * n; ++k) ends_at[end_vertex[k]].push_back(static_cast<int>(k));
  for (size_t v = 0; v < ends_at.size(); ++v) {
    if (ends_at[v].size() == 1)
      throw Error(name + ": open loop: the end point " + fmt(vertex_point[v]) +
                  " meets no other element within the gap tolerance " + std::to_string(gap) +
                  origin(ends_at[v][0] / 2));
    if (ends_at[v].size() > 2)
      throw Error(name + ": " + std::to_string(ends_at[v].size()) + " elements meet at " + fmt(vertex_point[v]) +
                  " (a loop may not branch)" + origin(ends_at[v][0] / 2));
  }
  // Walk the loops, reversing elements so that each starts where the previous one ends.
  std::vector<bool> used(n, false);
  std::vector<Loop> loops;
  for (size_t first = 0; first < n; ++first) {
    if (used[first]) continue;
    Loop loop;
    size_t cur = first;
    bool forward = true;
    while (!used[cur]) {
      used[cur] = true;
      Element e = forward ? elements[cur] : reversed(elements[cur]);
      const int from = end_vertex[2 * cur + (forward ? 0 : 1)];
      const int to = end_vertex[2 * cur + (forward ? 1 : 0)];
      setStartPoint(e, vertex_point[from]);
      setEndPoint(e, vertex_point[to]);
      loop.elements.push_back(std::move(e));
      const auto& at = ends_at[to];
      const int here = static_cast<int>(2 * cur + (forward ? 1 : 0));
      const int other = at[0] == here ? at[1] : at[0];
      cur = static_cast<size_t>(other / 2);
      forward = other % 2 == 0;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

Loaded load(const std::string& path, const Tolerances& tol) {
  const std::string text = readFile(path);
  const std::string ext = lowerExtension(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(path + ": the file is empty");
  Drawing d;
  if (ext == ".json") d = readJson(text, path);
  else if (ext == ".poly") d = readPoly(text, path, tol);
  else if (ext == ".svg") d = readSvg(text, path, tol);
  else if (ext == ".dxf") d = readDxf(text, path, tol);
  else throw Error(path + ": unsupported input format '" + ext + "' (use .svg, .dxf, .poly or .json)");

  Loaded out;
  for (auto& w : d.warnings) out.warnings.push_back(path + ": " + w);
  if (d.regions.empty()) {
    // Loose loops: check them as a set (crossings between any two), then sort into regions.
    if (d.loops.empty()) throw Error(path + ": no closed outlines found");
    const double diagonal = drawingBox(d.loops).diagonal();
    for (const auto& w : tidy(d.loops, diagonal, tol)) out.warnings.push_back(path + ": " + w.message());
    std::vector<Loop> loops;
    std::vector<std::string> origins;
    for (size_t i = 0; i < d.loops.size(); ++i)
      if (!d.loops[i].elements.empty()) {
        loops.push_back(std::move(d.loops[i]));
        origins.push_back(i < d.loop_origins.size() ? d.loop_origins[i] : "");
      }
    throwFirstError(validateLoops(loops, diagonal, tol), path, "", origins);
    d.regions = assembleRegions(std::move(loops), d.fill_rule);
    if (d.regions.empty()) throw Error(path + ": no filled region (every loop is a hole under the fill rule)");
  }
  for (size_t r = 0; r < d.regions.size(); ++r) {
    Shape& s = d.regions[r];
    const std::string suffix = d.regions.size() > 1 ? " of region " + std::to_string(r + 1) : "";
    for (const auto& w : tidy(s, tol)) out.warnings.push_back(path + ": " + w.message() + suffix);
    throwFirstError(validate(s, tol), path, suffix, {});
    out.regions.push_back(normalize(std::move(s)));
  }
  return out;
}

}  // namespace matmesh::io
