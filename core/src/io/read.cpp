// Reading a file by extension and chaining loose elements into loops: what the readers share. What is
// done with a drawing once read (tidy, validate, sort into regions) is the preparation stage's
// (core/src/pipeline/prepare.cpp).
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
                             const std::vector<std::string>* origins, std::vector<std::string>* warnings) {
  const size_t n = elements.size();
  auto origin = [&](size_t i) {
    return origins && i < origins->size() ? " (" + (*origins)[i] + ")" : std::string();
  };
  // The 2n end points fall into vertices: points closer than `gap` are one vertex, and so, transitively,
  // are points joined through others (a short element's two ends and whatever meets them). A hash grid
  // with cells of size `gap` finds the candidates in the 3x3 neighbourhood; union-find joins them.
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
  grid.reserve(2 * n);  // up to one cell per end point: no rehashing as it fills
  std::vector<Vec2> point(2 * n);  // 2i: start of element i, 2i+1: its end
  std::vector<int> root(2 * n);
  auto find = [&](int k) {
    while (root[k] != k) k = root[k] = root[root[k]];
    return k;
  };
  for (size_t k = 0; k < 2 * n; ++k) {
    const Vec2 p = k % 2 == 0 ? startPoint(elements[k / 2]) : endPoint(elements[k / 2]);
    if (!isFinite(p)) throw Error(name + ": element end point is not finite" + origin(k / 2));
    const double kx = std::floor(p.x / cell), ky = std::floor(p.y / cell);
    if (!(std::abs(kx) < 1e18 && std::abs(ky) < 1e18))
      throw Error(name + ": coordinates too large for the gap tolerance at " + fmt(p) + origin(k / 2));
    const Key key{static_cast<long long>(kx), static_cast<long long>(ky)};
    point[k] = p;
    root[k] = static_cast<int>(k);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = grid.find({key.x + dx, key.y + dy});
        if (it == grid.end()) continue;
        for (int j : it->second)
          if (distance(p, point[j]) <= gap) root[find(j)] = find(static_cast<int>(k));
      }
    grid[key].push_back(static_cast<int>(k));
  }
  std::vector<int> end_vertex(2 * n);
  for (size_t k = 0; k < 2 * n; ++k) end_vertex[k] = find(static_cast<int>(k));
  std::vector<std::vector<int>> ends_at(2 * n);
  for (size_t k = 0; k < 2 * n; ++k) ends_at[end_vertex[k]].push_back(static_cast<int>(k));
  // An element whose two ends are one vertex and that fits within the gap of one point is degenerate:
  // dropped, its neighbours meet at that vertex. A longer one is a loop by itself (a near-full arc).
  std::vector<bool> dropped(n, false);
  for (size_t i = 0; i < n; ++i) {
    const int v = end_vertex[2 * i];
    const double len = length(elements[i]);
    if (v != end_vertex[2 * i + 1] || !(len <= 2 * gap)) continue;
    dropped[i] = true;
    std::erase_if(ends_at[v], [&](int k) { return static_cast<size_t>(k / 2) == i; });
    if (warnings) {
      std::ostringstream w;
      w.precision(6);
      w << "dropped a degenerate " << kindName(kindOf(elements[i])) << " (length " << len
        << ", its ends within the join tolerance of one point)" << origin(i);
      warnings->push_back(w.str());
    }
  }
  // Each vertex must join exactly two element ends.
  for (size_t v = 0; v < ends_at.size(); ++v) {
    if (ends_at[v].size() == 1)
      throw Error(name + ": open loop: the end point " + fmt(point[v]) +
                  " meets no other element within the gap tolerance " + std::to_string(gap) +
                  origin(ends_at[v][0] / 2));
    if (ends_at[v].size() > 2)
      throw Error(name + ": " + std::to_string(ends_at[v].size()) + " elements meet at " + fmt(point[v]) +
                  " (a loop may not branch)" + origin(ends_at[v][0] / 2));
  }
  // Walk the loops, reversing elements so that each starts where the previous one ends, then join the
  // ends at each vertex exactly (joinEnds keeps arc end points on their circles).
  std::vector<bool> used = dropped;
  std::vector<Loop> loops;
  for (size_t first = 0; first < n; ++first) {
    if (used[first]) continue;
    Loop loop;
    size_t cur = first;
    bool forward = true;
    while (!used[cur]) {
      used[cur] = true;
      loop.elements.push_back(forward ? elements[cur] : reversed(elements[cur]));
      const int to = end_vertex[2 * cur + (forward ? 1 : 0)];
      const auto& at = ends_at[to];
      const int here = static_cast<int>(2 * cur + (forward ? 1 : 0));
      const int other = at[0] == here ? at[1] : at[0];
      cur = static_cast<size_t>(other / 2);
      forward = other % 2 == 0;
    }
    auto& es = loop.elements;
    for (size_t k = 0; k < es.size(); ++k) joinEnds(es[k], es[(k + 1) % es.size()], 2 * gap);
    loops.push_back(std::move(loop));
  }
  return loops;
}

Drawing readDrawing(const std::string& path, const Tolerances& tol) {
  const std::string text = readFile(path);
  const std::string ext = lowerExtension(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(path + ": the file is empty");
  if (ext == ".json") return readJson(text, path);
  if (ext == ".poly") return readPoly(text, path, tol);
  if (ext == ".svg") return readSvg(text, path, tol);
  if (ext == ".dxf") return readDxf(text, path, tol);
  throw Error(path + ": unsupported input format '" + ext + "' (use .svg, .dxf, .poly or .json)");
}

}  // namespace matmesh::io
