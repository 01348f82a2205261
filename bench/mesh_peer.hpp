// What the mesh benchmark's programs share (bench/README.md, "The mesh benchmark"): reading Triangle's
// .poly as plain segments, loops and hole seeds for the peers (CGAL, Gmsh), their command line, and the
// one JSON line of figures every mesher prints. The figures of every mesher come from one function,
// matmesh::meshQuality (the same angles and matmesh::radiusRatio that `matmesh mesh --stats` reports), so
// that the table compares meshes and not measuring code.
#pragma once

#include <array>
#include <chrono>
#include <matmesh/geometry.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace matmesh::bench {

/// A .poly file as the peers take it: points in file order, segments as index pairs into them, and the
/// file's hole points. Vertex numbers may start at 0 or 1 (or anywhere); they are mapped to positions.
struct PolyFile {
  std::vector<Vec2> points;
  std::vector<std::array<int, 2>> segments;
  std::vector<Vec2> holes;
};

/// Reads `path`; throws std::runtime_error("PATH: what, at line N") on anything it does not understand.
/// Only what the benchmark's inputs use: vertices in the file (not a separate .node), segments, holes;
/// regional attributes after the holes are ignored.
PolyFile readPolyFile(const std::string& path);

/// The closed loops the segments form, as point indices in walking order (loop[i] → loop[i+1], the last
/// back to the first). Throws std::runtime_error when a point is not on exactly two segments.
std::vector<std::vector<int>> polyLoops(const PolyFile& poly);

/// A point strictly inside the simple polygon `loop`: the middle of the first two crossings, from the
/// left, of a horizontal line through the middle of one edge's y-range (between those two crossings
/// the line is inside the loop).
Vec2 pointInside(const std::vector<Vec2>& points, const std::vector<int>& loop);

/// The seeds of the holes: the file's hole points, or, where the file names none, a point inside every
/// loop but the one of largest area (the outer loop; the benchmark's holes do not nest).
std::vector<Vec2> holeSeeds(const PolyFile& poly, const std::vector<std::vector<int>>& loops);

/// `PROGRAM IN.poly [--max-size H]`: H = 0 means no size input.
struct PeerArgs {
  std::string input;
  double max_size = 0.0;
};
/// Parses the command line (CLI11); exits with usage (status 2) on bad arguments.
PeerArgs parsePeerArgs(int argc, char** argv, const std::string& description);

/// The figures of a mesh as one JSON object: mesher, file, triangles, nodes, min/max angle in degrees,
/// mean/min radius ratio, area, and the given seconds (e.g. {"read": …, "mesh": …}; "seconds" is the
/// meshing time alone, seconds["mesh"]). Triangles may be of either orientation.
nlohmann::ordered_json meshFigures(const std::string& mesher, const std::string& file,
                                   std::vector<Vec2> nodes, std::vector<std::array<int, 3>> triangles,
                                   const nlohmann::ordered_json& seconds);

/// Seconds since `t0` on the steady clock.
inline double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace matmesh::bench
