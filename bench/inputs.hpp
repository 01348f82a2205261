// The benchmark inputs: the same shapes for our medial axis and for the peers, generated from a seed.
//
// Every vertex lies on an integer grid spanning about 2^30 units, so Boost.Polygon (int32 coordinates)
// gets exactly the segments our engine gets as lines. Arcs go to our engine as arcs and to the peers
// sampled to polylines within 1e-4 of the bounding-box diagonal (the default curve tolerance), with
// snapped vertices.
#pragma once

#include <cstdint>
#include <matmesh/shape.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace matmesh::bench {

struct IPoint {
  int32_t x = 0, y = 0;
  bool operator==(const IPoint&) const = default;
};

/// A closed polyline on the integer grid: point i joins point i+1, the last joins the first.
using IntLoop = std::vector<IPoint>;

/// One benchmark input. `shape` is what computeMedialAxis gets; `loops` the segments for the peers
/// (the same segments for polygons, the sampled arcs otherwise).
struct Input {
  Shape shape;
  std::vector<IntLoop> loops;
  double sampling_tolerance = 0.0;  // for shapes with arcs, in the units of `shape`

  size_t elements() const;
  size_t segments() const;
};

enum class Family {
  Star,           // one random star polygon: sorted random angles, radius in [0.3, 1] per vertex
  PlateSquares,   // a square plate with g×g square holes on a grid (degenerate: many co-circular points)
  PlatePolygons,  // a square plate with g×g jittered star hexagons as holes
  PlateCircles,   // the PlateSquares layout with full circles (one arc each) instead of squares
  BentStar,       // the Star polygon with every edge bent into an arc (random bulge sign and size)
};

const char* familyName(Family f);
std::optional<Family> parseFamily(std::string_view name);
std::vector<Family> allFamilies();
bool hasArcs(Family f);

/// The input of family f whose size parameter is n: n segments for the polygon families (exactly for
/// Star and BentStar, about n for the plates), n/4 circles for PlateCircles (the PlateSquares layout
/// at the same n). Deterministic in (f, n, seed). `shape` is in units of the whole grid (grid
/// coordinates times 2^-30, an exact scaling: the same doubles up to the exponent) unless
/// `grid_coordinates`, which gives our engine the integers themselves.
Input makeInput(Family f, size_t n, uint64_t seed, bool grid_coordinates = false);

}  // namespace matmesh::bench
