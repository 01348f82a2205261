// Layers of the `mesh` stage: the fine triangle mesh of every region (Gursoy & Patrikalakis 4.2.3,
// 4.2.4), each triangle filled by its quality — the minimum angle or the radius ratio 2·r_in/r_circ, both
// from the core's meshQuality — with its edges drawn from the same buffers as a wireframe, and the worst
// triangles outlined so a sliver shows at any zoom. The summary of the quality (counts, minimum,
// maximum, mean, a histogram, the worst triangles) is built with the layers, once per result.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "scene/mat_domain.hpp"

namespace matmesh::viewer {

namespace layer {
inline constexpr const char* kMeshFill = "Mesh quality";
inline constexpr const char* kMeshEdges = "Mesh edges";
inline constexpr const char* kWorstTriangle = "Worst triangles";
inline constexpr const char* kRefineTargets = "Refinement targets";
}  // namespace layer

enum class QualityMeasure { MinAngle, RadiusRatio };

/// The quality of one triangle: its smallest angle in degrees and its radius ratio (meshQuality's).
struct TriangleQuality {
  double min_angle_deg = 0.0, radius_ratio = 0.0;
};
TriangleQuality triangleQuality(Vec2 a, Vec2 b, Vec2 c);

/// The measure's value, and its value as a fraction of the best (60° or a radius ratio of 1): where the
/// colour bar puts it.
double qualityValue(QualityMeasure m, const TriangleQuality& q);
double qualityFraction(QualityMeasure m, double value);
/// "min angle" or "radius ratio"; the best value (60 or 1).
const char* qualityName(QualityMeasure m);
double bestQuality(QualityMeasure m);

/// How many worst triangles the summary lists and the worst layer outlines.
constexpr int kWorstListed = 20;
constexpr int kHistogramBins = 20;

/// What the mesh panel and the status bar show of the meshes of all domains, in one measure.
struct MeshSummary {
  QualityMeasure measure = QualityMeasure::RadiusRatio;
  size_t nodes = 0, triangles = 0;
  double min = 0.0, max = 0.0, mean = 0.0;       // of the measure
  std::array<int, kHistogramBins> histogram{};   // counts over [0, best], evenly
  std::vector<std::pair<PickId, double>> worst;  // up to kWorstListed triangles, worst first, and value
  double typical_size = 0.0;  // the side of a square of a triangle's mean area: how fine the mesh looks
};

/// Rebuilds the mesh layers from every domain's fine mesh without an error and returns their summary;
/// `refine` are the mesh's refinement targets (MeshParams::refine), whose boundary elements (of the
/// loops the axis saw, as `matmesh mat` numbers them) or boxes are outlined. `tolerance` is the display
/// tolerance (world units) of their arcs.
MeshSummary buildMeshLayers(Scene& scene, const std::vector<MatDomain>& domains, QualityMeasure measure,
                            const std::vector<RefineTarget>& refine, double tolerance);

/// The opacity of the mesh's edges at `scale` pixels per world unit: 1 while a typical triangle is 12
/// pixels across or more, 0 below 4, so the lines never hide the quality fill.
float meshEdgeFade(const MeshSummary& summary, double scale);

/// The corners of the triangle a pick id names, or nothing when it names none of `domains`.
std::optional<std::array<Vec2, 3>> findTriangle(const std::vector<MatDomain>& domains, const PickId& id);

}  // namespace matmesh::viewer
