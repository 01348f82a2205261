// Layers of the `mat` stage: the medial axis transform (paper 3.1-3.3). MA branches coloured by their
// radius function r (per sample, so the colour runs along a branch; radiusColor maps r over the
// largest radius), the Voronoi edges that bound regions without being MA branches thin and grey, the
// branch points of each kind in a layer of its own (initial, intermediate, final: distinct colours and
// marker shapes, paper Fig. 3), and the maximal disc at the MA point under the pointer. Curves come
// from the core's samplers (mat_sample.hpp), so what is drawn is what `matmesh mat` writes.
#pragma once

#include <optional>
#include <vector>

#include "scene/mat_domain.hpp"

namespace matmesh::viewer {

namespace layer {
inline constexpr const char* kMaBranches = "MA branches";
inline constexpr const char* kVoronoiEdges = "Voronoi edges";
inline constexpr const char* kInitialPoints = "Initial branch points";
inline constexpr const char* kIntermediatePoints = "Intermediate branch points";
inline constexpr const char* kFinalPoints = "Final branch points";
inline constexpr const char* kDisc = "Maximal disc";
}  // namespace layer

/// The layer that holds the branch points of kind `k`, or nullptr for the boundary kinds (convex and
/// boundary vertices, where branches only end).
const char* branchPointLayer(BranchPoint::Kind k);

/// Rebuilds the branch and branch point layers of every domain without an error; `tolerance` is the
/// display tolerance (world units).
void buildMatLayers(Scene& scene, const std::vector<MatDomain>& domains, double tolerance);

/// A maximal disc: centred on the medial axis, touching the boundary (radius r = the radius function).
struct Disc {
  Vec2 center{0.0};
  double radius = 0.0;
};

/// The disc at the point of branch `id` nearest to `pointer` (r interpolated between samples taken
/// within `tolerance`), or at branch point `id`; none for other ids.
std::optional<Disc> discAt(const std::vector<MatDomain>& domains, const PickId& id, Vec2 pointer,
                           double tolerance);

/// Rebuilds the maximal disc layer: the disc's circle and its centre, empty without a disc.
void buildDiscLayer(Scene& scene, const std::optional<Disc>& disc, double tolerance);

}  // namespace matmesh::viewer
