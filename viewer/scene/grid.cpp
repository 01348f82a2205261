// Grid spacing, snapping and layers (grid.hpp).
#include "scene/grid.hpp"

#include <cmath>

namespace matmesh::viewer {

double autoGridSpacing(double scale, double min_px) {
  const double min_world = min_px / scale;
  const double decade = std::pow(10.0, std::floor(std::log10(min_world)));
  for (double step : {1.0, 2.0, 5.0, 10.0})
    if (step * decade >= min_world) return step * decade;
  return 10.0 * decade;
}

Vec2 snapToGrid(Vec2 p, double spacing) {
  return {std::round(p.x / spacing) * spacing, std::round(p.y / spacing) * spacing};
}

void buildGrid(Scene& scene, const Camera& camera, double spacing, bool show) {
  LayerStyle grid_style;
  grid_style.color = palette::kGrid;
  grid_style.line_width_px = 1.0f;
  LayerStyle axes_style = grid_style;
  axes_style.color = palette::kGridAxis;
  axes_style.line_width_px = 1.5f;
  Layer& grid = scene.rebuild(layer::kGrid, "Draw", LayerZ::Grid, grid_style);
  Layer& axes = scene.rebuild(layer::kGridAxes, "Draw", LayerZ::Grid, axes_style);
  if (!show || !(spacing > 0) || spacing * camera.scale() < 4.0) return;
  const Box v = camera.visibleWorld();
  const double x0 = std::floor(v.min.x / spacing), x1 = std::ceil(v.max.x / spacing);
  const double y0 = std::floor(v.min.y / spacing), y1 = std::ceil(v.max.y / spacing);
  for (double i = x0; i <= x1; ++i)
    grid.lines.push_back({{{i * spacing, v.min.y}, {i * spacing, v.max.y}}, false, {}, {}});
  for (double j = y0; j <= y1; ++j)
    grid.lines.push_back({{{v.min.x, j * spacing}, {v.max.x, j * spacing}}, false, {}, {}});
  if (v.min.x <= 0 && v.max.x >= 0) axes.lines.push_back({{{0.0, v.min.y}, {0.0, v.max.y}}, false, {}, {}});
  if (v.min.y <= 0 && v.max.y >= 0) axes.lines.push_back({{{v.min.x, 0.0}, {v.max.x, 0.0}}, false, {}, {}});
}

}  // namespace matmesh::viewer
