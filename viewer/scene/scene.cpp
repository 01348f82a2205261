// Layers and picking (scene.hpp).
#include "scene/scene.hpp"

#include <algorithm>

namespace matmesh::viewer {

Box Layer::bounds() const {
  Box b;
  for (const auto& l : lines)
    for (Vec2 p : l.points) b.add(p);
  for (const auto& m : markers) b.add(m.position);
  for (const auto& r : fill_rings)
    for (Vec2 p : r) b.add(p);
  return b;
}

Layer& Scene::rebuild(const std::string& name, const std::string& group, LayerZ z,
                      const LayerStyle& defaults) {
  Layer* layer = find(name);
  if (!layer) {
    Layer fresh;
    fresh.name = name;
    fresh.group = group;
    fresh.z = z;
    fresh.style = defaults;
    // Keep draw order: after every layer of lower or equal z, before the first higher one.
    auto at = std::find_if(layers_.begin(), layers_.end(), [z](const Layer& l) { return l.z > z; });
    layer = &*layers_.insert(at, std::move(fresh));
  }
  layer->lines.clear();
  layer->markers.clear();
  layer->fill_rings.clear();
  layer->revision = next_revision_++;
  return *layer;
}

void Scene::clear(const std::string& name) {
  Layer* layer = find(name);
  if (layer && !layer->empty()) {
    layer->lines.clear();
    layer->markers.clear();
    layer->fill_rings.clear();
    layer->revision = next_revision_++;
  }
}

Layer* Scene::find(const std::string& name) {
  auto it = std::find_if(layers_.begin(), layers_.end(), [&](const Layer& l) { return l.name == name; });
  return it == layers_.end() ? nullptr : &*it;
}

const Layer* Scene::find(const std::string& name) const { return const_cast<Scene*>(this)->find(name); }

std::optional<Hit> Scene::pick(const Camera& camera, Vec2 pixel, double radius_px) const {
  const Vec2 w = camera.pixelToWorld(pixel);
  const double radius = radius_px / camera.scale();
  std::optional<Hit> best;
  // Layers are in draw order, so `<=` lets a later (upper) layer win a tie.
  auto consider = [&](const Layer& layer, const PickId& id, double d) {
    if (d <= radius && (!best || d * camera.scale() <= best->distance_px))
      best = Hit{id, layer.name, d * camera.scale()};
  };
  for (const auto& layer : layers_) {
    if (!layer.pickable || !layer.style.visible) continue;
    for (const auto& line : layer.lines) {
      if (!line.pick || line.points.empty()) continue;
      const size_t n = line.points.size();
      const size_t segments = line.closed ? n : n - 1;
      if (n == 1) consider(layer, line.pick, distance(w, line.points[0]));
      for (size_t i = 0; i < segments; ++i) {
        const Vec2 a = line.points[i], b = line.points[(i + 1) % n];
        consider(layer, line.pick, distanceToSegment(w, a, b));
      }
    }
    for (const auto& m : layer.markers)
      if (m.pick) consider(layer, m.pick, distance(w, m.position));
  }
  return best;
}

}  // namespace matmesh::viewer
