// Layers and picking (scene.hpp).
#include "scene/scene.hpp"

#include <algorithm>

namespace matmesh::viewer {
namespace {

void clearGeometry(Layer& l) {
  l.lines.clear();
  l.markers.clear();
  l.fill_rings.clear();
  l.ring_colors.clear();
  l.ring_picks.clear();
  l.triangles = {};
}

// Even-odd inside test of one closed ring (the last point joins the first).
bool insideRing(const std::vector<Vec2>& ring, Vec2 p) {
  bool in = false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

// Inside or on a counter-clockwise triangle.
bool insideTriangle(Vec2 a, Vec2 b, Vec2 c, Vec2 p) {
  return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0;
}

}  // namespace

Box Layer::bounds() const {
  Box b;
  for (const auto& l : lines)
    for (Vec2 p : l.points) b.add(p);
  for (const auto& m : markers) b.add(m.position);
  for (const auto& r : fill_rings)
    for (Vec2 p : r) b.add(p);
  for (Vec2 p : triangles.nodes) b.add(p);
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
  clearGeometry(*layer);
  layer->revision = next_revision_++;
  return *layer;
}

void Scene::clear(const std::string& name) {
  Layer* layer = find(name);
  if (layer && !layer->empty()) {
    clearGeometry(*layer);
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
      // A marker is hit anywhere on its drawn shape, so a branch point wins over the branches ending there.
      if (m.pick)
        consider(layer, m.pick,
                 std::max(0.0, distance(w, m.position) - 0.5 * layer.style.marker_size_px / camera.scale()));
  }
  if (best) return best;
  for (auto it = layers_.rbegin(); it != layers_.rend(); ++it) {
    if (!it->pickable || !it->style.visible) continue;
    for (size_t r = 0; r < it->ring_picks.size() && r < it->fill_rings.size(); ++r)
      if (it->ring_picks[r] && it->fill_rings[r].size() > 2 && insideRing(it->fill_rings[r], w))
        return Hit{it->ring_picks[r], it->name, 0.0};
    const Triangles& t = it->triangles;
    for (size_t i = 0; i < t.picks.size() && i < t.corners.size(); ++i)
      if (t.picks[i] && insideTriangle(t.nodes[size_t(t.corners[i][0])], t.nodes[size_t(t.corners[i][1])],
                                       t.nodes[size_t(t.corners[i][2])], w))
        return Hit{t.picks[i], it->name, 0.0};
  }
  return best;
}

}  // namespace matmesh::viewer
