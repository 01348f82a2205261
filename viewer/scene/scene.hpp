// The GL-free model of what the viewer draws: named layers of polylines, markers, filled rings and
// triangles in world coordinates, with a style each, and picking against them. Stage builders
// (shape_layers.hpp, draft_layers.hpp, and one per later stage: offsets, medial axis, regions,
// subdomains, mesh) fill layers from core results; the renderer only turns layers into pixels, so
// everything the picture shows can be checked here without a GL context.
//
// Dirty flags (earcut's visualiser): every geometry change gives a layer a new `revision`, which the
// renderer compares with what it uploaded; style changes (colour, width, visibility) are uniforms and
// never re-upload or rebuild anything.
#pragma once

#include <array>
#include <cstdint>
#include <list>
#include <optional>
#include <string>
#include <vector>

#include "scene/camera.hpp"
#include "scene/color.hpp"

namespace matmesh::viewer {

/// What a picked item stands for in the core's results: a boundary element of the document (region,
/// loop, element), or an item of the medial axis of document region `region` (a domain): an MA branch
/// or Voronoi edge, a branch point, or a Voronoi region, by its index in that MedialAxis.
struct PickId {
  enum class Kind { None, BoundaryElement, Branch, BranchPoint, VoronoiRegion, Subdomain, Triangle };
  Kind kind = Kind::None;
  int region = -1;   // index into the regions of the document
  int loop = -1;     // 0 the outer loop, k > 0 holes[k - 1] (validate.hpp's numbering)
  int element = -1;  // index into the loop's elements
  int index = -1;    // medial axis items: index into branches, branch_points or regions; a subdomain's
                     // index in its Decomposition, a triangle's in its Mesh

  static PickId boundaryElement(int region, int loop, int element) {
    return {Kind::BoundaryElement, region, loop, element, -1};
  }
  static PickId branch(int domain, int b) { return {Kind::Branch, domain, -1, -1, b}; }
  static PickId branchPoint(int domain, int p) { return {Kind::BranchPoint, domain, -1, -1, p}; }
  static PickId voronoiRegion(int domain, int r) { return {Kind::VoronoiRegion, domain, -1, -1, r}; }
  static PickId subdomain(int domain, int s) { return {Kind::Subdomain, domain, -1, -1, s}; }
  static PickId triangle(int domain, int t) { return {Kind::Triangle, domain, -1, -1, t}; }
  explicit operator bool() const { return kind != Kind::None; }
  bool operator==(const PickId&) const = default;
};

struct Polyline {
  std::vector<Vec2> points;
  bool closed = false;  // joins the last point back to the first
  PickId pick;
  std::vector<Color> colors;  // one per point, times the layer's colour, blended along segments; empty: white
};

/// Triangles, each filled alone in its own colour (times the layer's): a mesh of many thousand triangles
/// drawn in one call.
struct Triangles {
  std::vector<Vec2> nodes;
  std::vector<std::array<int, 3>> corners;  // indices into nodes, counter-clockwise
  std::vector<Color> colors;                // one per triangle
  std::vector<PickId> picks;                // one per triangle when they answer `pick` (inside is a hit)
  bool empty() const { return corners.empty(); }
};

struct Marker {
  Vec2 position{0.0};
  PickId pick;
};

enum class MarkerShape { Circle, Ring, Square, Diamond, Cross };

struct LayerStyle {
  Color color;
  float line_width_px = 2.0f;  // logical pixels (times the UI scale on HiDPI screens)
  MarkerShape marker = MarkerShape::Circle;
  float marker_size_px = 7.0f;  // diameter, logical pixels
  bool visible = true;
};

inline LayerStyle lineStyle(Color c, float width) {
  LayerStyle s;
  s.color = c;
  s.line_width_px = width;
  return s;
}

inline LayerStyle markerStyle(Color c, MarkerShape shape, float size) {
  LayerStyle s;
  s.color = c;
  s.marker = shape;
  s.marker_size_px = size;
  return s;
}

/// Draw order of layers, bottom first: fills under boundaries under markers under overlays.
enum class LayerZ : int {
  Grid = 0,
  Fill = 10,
  Regions = 12,
  Burnt = 14,
  Boundary = 20,
  MatEdges = 22,
  Contours = 25,
  MaBranches = 27,
  Subdomains = 16,
  MeshFill = 17,
  MeshEdges = 18,
  Approximation = 30,
  Ends = 40,
  BranchPoints = 45,
  Draft = 50,
  Problem = 60,
  Disc = 65,
  Selection = 70,
  Event = 75,
  Hover = 80
};

struct Layer {
  std::string name;   // unique; the key that keeps a person's style across rebuilds
  std::string group;  // heading in the layer panel ("Shape", "Draw", "Overlay")
  LayerZ z = LayerZ::Boundary;
  LayerStyle style;
  bool pickable = false;  // its items answer `pick`
  std::vector<Polyline> lines;
  std::vector<Marker> markers;
  std::vector<std::vector<Vec2>> fill_rings;  // filled together by the even-odd rule (holes subtract)
  std::vector<Color> ring_colors;  // one per ring: each ring filled alone in its colour (times the layer's)
  std::vector<PickId> ring_picks;  // one per ring when the rings answer `pick` (inside counts as a hit)
  Triangles triangles;
  /// The name of another layer whose triangles this one draws as their edges, in its own colour, from
  /// that layer's buffers (a wireframe over a fill; hiding either leaves the other). Kept across rebuilds.
  std::string edges_of;
  /// Drawn into a picture of the view once and reused while it, its style and the view stay the same
  /// (a mesh too large for a software rasteriser to draw every frame); consecutive cached layers share one.
  bool cached = false;
  /// Multiplies the style's alpha; set by the viewer from the zoom, not by a person (the mesh's edges
  /// fade out where its triangles are only a few pixels across and the lines would hide the fill).
  float fade = 1.0f;
  std::uint64_t revision = 0;

  bool empty() const { return lines.empty() && markers.empty() && fill_rings.empty() && triangles.empty(); }
  Box bounds() const;
};

/// The nearest pickable item to a pixel.
struct Hit {
  PickId id;
  std::string layer;
  double distance_px = 0.0;
};

class Scene {
 public:
  /// The layer called `name` with its geometry cleared and a new revision, created with `group`, `z`
  /// and `defaults` the first time; an existing layer keeps its style. Fill it through the reference,
  /// which stays valid for the scene's life (layers are never removed).
  Layer& rebuild(const std::string& name, const std::string& group, LayerZ z, const LayerStyle& defaults);
  /// Clears a layer's geometry if the layer exists (a stage that has nothing to show right now).
  void clear(const std::string& name);

  Layer* find(const std::string& name);
  const Layer* find(const std::string& name) const;
  /// In draw order (ascending z, then creation order).
  const std::list<Layer>& layers() const { return layers_; }
  std::list<Layer>& layers() { return layers_; }

  /// The nearest item of a visible pickable layer within `radius_px` of `pixel` (a marker's distance
  /// counted from the edge of its drawn shape); on equal distance the topmost layer wins. A pickable ring
  /// or triangle containing the pixel answers only when no line or marker is near (a region under its own
  /// boundary). Brute force: fine for the interactive sizes of shapes, and well under a millisecond over
  /// the 200,000 triangles of a large mesh.
  std::optional<Hit> pick(const Camera& camera, Vec2 pixel, double radius_px) const;

 private:
  std::list<Layer> layers_;  // a list: builders hold references to several layers while creating more
  std::uint64_t next_revision_ = 1;
};

}  // namespace matmesh::viewer
