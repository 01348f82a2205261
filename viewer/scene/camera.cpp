// Camera arithmetic (camera.hpp). All in double; the renderer converts to float only relative to the
// scene's origin, so large coordinates keep their precision on screen.
#include "scene/camera.hpp"

#include <algorithm>

namespace matmesh::viewer {

Vec2 Camera::worldToPixel(Vec2 w) const {
  const Vec2 d = (w - center_) * scale_;
  return {0.5 * viewport_.x + d.x, 0.5 * viewport_.y - d.y};
}

Vec2 Camera::pixelToWorld(Vec2 p) const {
  return center_ + Vec2{p.x - 0.5 * viewport_.x, 0.5 * viewport_.y - p.y} / scale_;
}

Box Camera::visibleWorld() const {
  Box b;
  b.add(pixelToWorld({0.0, 0.0}));
  b.add(pixelToWorld(viewport_));
  return b;
}

void Camera::panBy(Vec2 delta_px) { center_ -= Vec2{delta_px.x, -delta_px.y} / scale_; }

void Camera::zoomAbout(Vec2 pixel, double factor) {
  const Vec2 anchor = pixelToWorld(pixel);
  scale_ = std::clamp(scale_ * factor, fit_scale_ / kZoomRange, fit_scale_ * kZoomRange);
  // Solve worldToPixel(anchor) == pixel for the centre.
  center_ = anchor - Vec2{pixel.x - 0.5 * viewport_.x, 0.5 * viewport_.y - pixel.y} / scale_;
}

void Camera::fit(const Box& box, const PixelRect& rect, double margin_px) {
  if (box.empty()) return;
  const Vec2 room{std::max(rect.size().x - 2.0 * margin_px, 1.0),
                  std::max(rect.size().y - 2.0 * margin_px, 1.0)};
  const Vec2 size = box.size();
  if (size.x > 0 || size.y > 0) {
    const double sx = size.x > 0 ? room.x / size.x : room.y / size.y;
    const double sy = size.y > 0 ? room.y / size.y : sx;
    scale_ = std::min(sx, sy);
    fit_scale_ = scale_;
  }
  // The box centre goes to the rect centre, which need not be the viewport centre (panels).
  const Vec2 box_center = 0.5 * (box.min + box.max);
  const Vec2 off = rect.center() - 0.5 * viewport_;
  center_ = box_center - Vec2{off.x, -off.y} / scale_;
}

}  // namespace matmesh::viewer
