// matmesh-bench-mesh-input FAMILY N SEED OUT.poly: writes one input of the mesh benchmark as Triangle's
// .poly, from the medial axis benchmark's generator (inputs.hpp: the same star polygons and square plates,
// deterministic in family, size and seed) or, for `wavy-star`, from the one below, and prints one JSON
// line describing it (vertices, holes, area, bounding box). Coordinates are the generator's grid times 2^-30,
// written with 17 significant digits so that every reader gets the same doubles; the hole points are inside
// each hole loop (mesh_peer.hpp pointInside), so that CGAL and Triangle-style readers leave the holes out.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>

#include "inputs.hpp"
#include "mesh_peer.hpp"

using namespace matmesh;
using namespace matmesh::bench;

namespace {

constexpr double kGrid = 1073741824.0;  // 2^30, as inputs.cpp

// A star polygon of n vertices without sharp corners, for the boundary-dominated inputs: angles evenly
// spaced and jittered by up to 0.2 of the spacing, radius a seven-lobed wave 0.5·(1 + 0.3·cos 7θ) of the
// half grid, times 1 + up to a quarter of the angular spacing at random. Neighbours then differ in radius
// by at most 0.5 of their distance along the circle (at least 0.6 spacings), so every edge is within 40°
// of the tangent and every corner blunt (interior angles about 100° to 260°): the mesh size comes from
// the boundary's edge length, not from a spike. (inputs.hpp's star draws each radius in [0.3, 1]: its spikes,
// far sharper than 1°, made CGAL refine the 10⁴ star into 1.4·10⁷ triangles and ours run past 10 minutes.)
// The angles increase strictly, so the polygon is star-shaped about the centre, hence simple.
IntLoop wavyStar(size_t n, uint64_t seed) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), 0x57a7u,
                    static_cast<uint32_t>(n)};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double step = 2 * kPi / static_cast<double>(n);
  IntLoop loop;
  loop.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const double a = step * (static_cast<double>(i) + 0.2 * u(rng));
    const double r = 0.5 * (1 + 0.3 * std::cos(7 * a)) * (1 + 0.25 * step * u(rng));
    const double scale = kGrid / 2 / 1.3;  // the largest radius, 0.5·1.3·(1 + step/4) of it, stays inside
    loop.push_back({static_cast<int32_t>(std::lround(kGrid / 2 + scale * r * std::cos(a))),
                    static_cast<int32_t>(std::lround(kGrid / 2 + scale * r * std::sin(a)))});
  }
  return loop;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: " << argv[0] << " star|plate-squares|plate-polygons N SEED OUT.poly\n";
    return 2;
  }
  const std::string name = argv[1];
  const auto family = parseFamily(name);
  if (name != "wavy-star" && (!family || hasArcs(*family))) {
    std::cerr << "error: family must be wavy-star or a polygon family of inputs.hpp (star, plate-squares, "
                 "plate-polygons)\n";
    return 2;
  }
  const size_t n = std::stoull(argv[2]);
  const uint64_t seed = std::stoull(argv[3]);
  Input in;
  if (family) {
    in = makeInput(*family, n, seed);
  } else {
    in.loops.push_back(wavyStar(n, seed));
  }
  constexpr double kScale = 1.0 / kGrid;  // exact

  std::vector<Vec2> points;
  std::vector<std::vector<int>> loops;
  for (const IntLoop& l : in.loops) {
    std::vector<int> loop;
    for (const IPoint p : l) {
      loop.push_back(static_cast<int>(points.size()));
      points.push_back({p.x * kScale, p.y * kScale});
    }
    loops.push_back(std::move(loop));
  }
  std::vector<Vec2> holes;
  for (size_t k = 1; k < loops.size(); ++k) holes.push_back(pointInside(points, loops[k]));

  // Built in memory, written at once; vertices and segments counted from 1 as in Triangle's examples.
  std::string text;
  text.reserve(points.size() * 64);
  char buf[128];
  std::snprintf(buf, sizeof buf, "# matmesh mesh benchmark: %s n=%zu seed=%llu\n%zu 2 0 0\n", name.c_str(), n,
                static_cast<unsigned long long>(seed), points.size());
  text += buf;
  for (size_t i = 0; i < points.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu %.17g %.17g\n", i + 1, points[i].x, points[i].y);
    text += buf;
  }
  std::snprintf(buf, sizeof buf, "%zu 0\n", points.size());
  text += buf;
  size_t segment = 0;
  for (const auto& loop : loops) {
    for (size_t i = 0; i < loop.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%zu %d %d\n", ++segment, loop[i] + 1, loop[(i + 1) % loop.size()] + 1);
      text += buf;
    }
  }
  std::snprintf(buf, sizeof buf, "%zu\n", holes.size());
  text += buf;
  for (size_t i = 0; i < holes.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu %.17g %.17g\n", i + 1, holes[i].x, holes[i].y);
    text += buf;
  }
  std::ofstream out(argv[4], std::ios::binary);
  out << text;
  if (!out.flush()) {
    std::cerr << "error: " << argv[4] << ": cannot write\n";
    return 1;
  }

  // Area and box from the points written, so that they describe the file whatever made it.
  Box box;
  for (const Vec2 p : points) box.add(p);
  double area = 0;
  for (const auto& loop : loops) {
    double a = 0;
    for (size_t i = 0; i < loop.size(); ++i) a += cross(points[loop[i]], points[loop[(i + 1) % loop.size()]]);
    area += (&loop == &loops.front() ? 0.5 : -0.5) * std::abs(a);
  }
  nlohmann::ordered_json j{{"family", name},
                           {"n", n},
                           {"seed", seed},
                           {"file", argv[4]},
                           {"vertices", points.size()},
                           {"segments", segment},
                           {"holes", holes.size()},
                           {"area", area},
                           {"bbox", {box.min.x, box.min.y, box.max.x, box.max.y}}};
  std::cout << j.dump() << std::endl;
  return 0;
}
