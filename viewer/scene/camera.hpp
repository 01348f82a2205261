// The 2D camera: maps world coordinates (the shape's, y up) to framebuffer pixels (origin at the top
// left, y down, the convention of ImGui and of PNG rows). Pan, zoom about a pixel and fit a box into a
// part of the viewport are exact inverses of each other, so a point under the cursor stays under it.
#pragma once

#include <matmesh/geometry.hpp>

namespace matmesh::viewer {

/// A rectangle in framebuffer pixels, min at the top left.
struct PixelRect {
  Vec2 min{0.0}, max{0.0};
  Vec2 size() const { return max - min; }
  Vec2 center() const { return 0.5 * (min + max); }
};

class Camera {
 public:
  /// Scale limits in pixels per world unit, relative to the scale a fit gave: zooming further than a
  /// factor 1e6 either way only shows float rounding on the GPU.
  static constexpr double kZoomRange = 1e6;

  /// Framebuffer size in pixels; the world centre stays at the viewport centre when it changes.
  void setViewport(Vec2 size_px) { viewport_ = size_px; }
  Vec2 viewport() const { return viewport_; }

  Vec2 center() const { return center_; }
  /// Pixels per world unit.
  double scale() const { return scale_; }

  Vec2 worldToPixel(Vec2 w) const;
  Vec2 pixelToWorld(Vec2 p) const;
  /// The world box the viewport shows.
  Box visibleWorld() const;

  /// Moves the picture by `delta_px` pixels (a drag).
  void panBy(Vec2 delta_px);
  /// Multiplies the scale by `factor` keeping the world point under `pixel` fixed.
  void zoomAbout(Vec2 pixel, double factor);
  /// Shows all of `box` inside `rect` with `margin_px` pixels to spare on every side, centred. An empty
  /// box or a box of zero size (one point) keeps the scale and only centres.
  void fit(const Box& box, const PixelRect& rect, double margin_px = 24.0);

 private:
  Vec2 viewport_{1.0, 1.0};
  Vec2 center_{0.0};        // world point at the viewport's centre
  double scale_ = 1.0;      // pixels per world unit
  double fit_scale_ = 1.0;  // the scale of the last fit, the reference of kZoomRange
};

}  // namespace matmesh::viewer
