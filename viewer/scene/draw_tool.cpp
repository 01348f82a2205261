// Draw-mode interaction (draw_tool.hpp).
#include "scene/draw_tool.hpp"

#include <limits>

#include "scene/grid.hpp"

namespace matmesh::viewer {

void DrawTool::reset(Draft d) {
  draft_ = std::move(d);
  undo_.clear();
  redo_.clear();
  active_ = {};
  changed();
}

void DrawTool::setSnap(bool on, double spacing) {
  snap_ = on && spacing > 0;
  spacing_ = spacing;
}

Vec2 DrawTool::snapped(Vec2 p) const { return snap_ ? snapToGrid(p, spacing_) : p; }

Handle DrawTool::handleAt(Vec2 p, double radius) const {
  Handle best;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t l = 0; l < draft_.loops.size(); ++l) {
    const DraftLoop& dl = draft_.loops[l];
    for (size_t i = 0; i < dl.points.size(); ++i) {
      const double d = distance(p, dl.points[i]);
      if (d <= radius && d < best_d) {
        best = {Handle::Kind::Vertex, int(l), int(i)};
        best_d = d;
      }
    }
  }
  if (best) return best;
  for (size_t l = 0; l < draft_.loops.size(); ++l) {
    const DraftLoop& dl = draft_.loops[l];
    for (size_t i = 0; i < dl.edgeCount(); ++i) {
      const double d = distance(p, dl.edgeMiddle(i));
      if (d <= radius && d < best_d) {
        best = {Handle::Kind::Edge, int(l), int(i)};
        best_d = d;
      }
    }
  }
  return best;
}

int DrawTool::openLoop() const {
  return !draft_.loops.empty() && !draft_.loops.back().closed ? int(draft_.loops.size()) - 1 : -1;
}

void DrawTool::begin() { before_ = draft_; }

void DrawTool::commit() {
  if (draft_ == before_) return;
  undo_.push_back(std::move(before_));
  if (undo_.size() > kHistoryLimit) undo_.erase(undo_.begin());
  redo_.clear();
}

void DrawTool::press(Vec2 p, double radius) {
  begin();
  press_point_ = p;
  radius_ = radius;
  moved_ = false;
  closes_ = false;
  active_ = handleAt(p, radius);
  if (active_.kind == Handle::Kind::Vertex) {
    const DraftLoop& dl = draft_.loops[size_t(active_.loop)];
    closes_ = active_.loop == openLoop() && active_.index == 0 && dl.points.size() >= 2;
    return;
  }
  if (active_) return;
  // A new vertex, which the press then drags into place.
  const Vec2 q = snapped(p);
  if (openLoop() < 0) draft_.loops.emplace_back();
  DraftLoop& dl = draft_.loops.back();
  if (!dl.points.empty() && dl.points.back() == q) return;  // a double click adds nothing
  dl.points.push_back(q);
  dl.bulges.push_back(0.0);
  active_ = {Handle::Kind::Vertex, int(draft_.loops.size()) - 1, int(dl.points.size()) - 1};
  moved_ = true;  // a new vertex follows the pointer from the start
  changed();
}

void DrawTool::drag(Vec2 p) {
  if (!active_) return;
  if (!moved_ && distance(p, press_point_) <= 0.5 * radius_) return;  // a click, not a drag, so far
  moved_ = true;
  DraftLoop& dl = draft_.loops[size_t(active_.loop)];
  if (active_.kind == Handle::Kind::Vertex) {
    const Vec2 q = snapped(p);
    if (dl.points[size_t(active_.index)] == q) return;
    dl.points[size_t(active_.index)] = q;
  } else {
    const size_t i = size_t(active_.index);
    const Vec2 a = dl.points[i], b = dl.points[(i + 1) % dl.points.size()];
    const double off_chord = distanceToSegment(p, a, b);
    const double bulge = off_chord <= radius_ ? 0.0 : bulgeThrough(a, b, p);
    if (dl.bulges[i] == bulge) return;
    dl.bulges[i] = bulge;
  }
  changed();
}

void DrawTool::release() {
  if (closes_ && !moved_) {
    draft_.loops[size_t(active_.loop)].closed = true;
    changed();
  }
  active_ = {};
  closes_ = false;
  commit();
}

bool DrawTool::removeAt(Vec2 p, double radius) {
  const Handle h = handleAt(p, radius);
  if (h.kind != Handle::Kind::Vertex) return false;
  begin();
  DraftLoop& dl = draft_.loops[size_t(h.loop)];
  const size_t i = size_t(h.index);
  dl.points.erase(dl.points.begin() + long(i));
  dl.bulges.erase(dl.bulges.begin() + long(i));
  // The edge that ended at the removed vertex now runs on to the next one: straighten it, since its
  // bend was for a different chord.
  if (!dl.points.empty()) dl.bulges[(i + dl.points.size() - 1) % dl.points.size()] = 0.0;
  if (dl.points.size() < 2 && (dl.closed || dl.points.empty()))
    draft_.loops.erase(draft_.loops.begin() + h.loop);
  changed();
  commit();
  return true;
}

bool DrawTool::closeOpenLoop() {
  const int open = openLoop();
  if (open < 0 || draft_.loops[size_t(open)].points.size() < 2) return false;
  begin();
  draft_.loops[size_t(open)].closed = true;
  changed();
  commit();
  return true;
}

bool DrawTool::dropOpenLoop() {
  const int open = openLoop();
  if (open < 0) return false;
  begin();
  draft_.loops.pop_back();
  changed();
  commit();
  return true;
}

bool DrawTool::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(draft_));
  draft_ = std::move(undo_.back());
  undo_.pop_back();
  active_ = {};
  changed();
  return true;
}

bool DrawTool::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(draft_));
  draft_ = std::move(redo_.back());
  redo_.pop_back();
  active_ = {};
  changed();
  return true;
}

}  // namespace matmesh::viewer
