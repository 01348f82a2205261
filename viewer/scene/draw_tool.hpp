// The draw mode's interaction, GL-free so it can be driven by tests: pointer events in world
// coordinates in, a Draft out, with undo and redo by snapshots (a draft is small; a snapshot is simpler
// and safer than inverse operations). The app converts mouse pixels to world points and pick radii.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/draft.hpp"

namespace matmesh::viewer {

/// A vertex or the bend handle in the middle of an edge.
struct Handle {
  enum class Kind { None, Vertex, Edge };
  Kind kind = Kind::None;
  int loop = -1;
  int index = -1;  // vertex index, or edge index (edge i starts at vertex i)
  explicit operator bool() const { return kind != Kind::None; }
  bool operator==(const Handle&) const = default;
};

class DrawTool {
 public:
  /// Undo steps kept; older snapshots are dropped.
  static constexpr size_t kHistoryLimit = 500;

  const Draft& draft() const { return draft_; }
  /// Changes whenever the draft does: the scene's dirty flag.
  std::uint64_t revision() const { return revision_; }
  /// Starts over from `d` (empty: a new drawing) with no history.
  void reset(Draft d = {});

  /// New and moved vertices snap to the nearest point of a grid of `spacing` world units when `on`
  /// (default off).
  void setSnap(bool on, double spacing);
  Vec2 snapped(Vec2 p) const;

  /// The handle nearest to p within `radius` (world units); vertices win over edge middles.
  Handle handleAt(Vec2 p, double radius) const;
  /// Index of the open loop (the one being drawn), or -1.
  int openLoop() const;

  /// Left button down at p. On a vertex: moves it while dragged; released without moving on the open
  /// loop's first vertex, closes the loop. On an edge's bend handle: bends the edge so it passes
  /// through the pointer (straight again within `radius` of the chord). Elsewhere: adds a vertex to the
  /// open loop (starting one if there is none) and moves it until the button is released.
  void press(Vec2 p, double radius);
  void drag(Vec2 p);
  void release();
  /// The handle being dragged (none between presses).
  Handle active() const { return active_; }

  /// Deletes the vertex within `radius` of p (a loop left with fewer than two vertices goes); returns
  /// whether there was one.
  bool removeAt(Vec2 p, double radius);
  /// Closes the open loop (needs two vertices: two bent edges make a lens); returns whether it did.
  bool closeOpenLoop();
  /// Drops the open loop; returns whether there was one.
  bool dropOpenLoop();

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  bool undo();
  bool redo();

 private:
  void begin();   // remembers the draft before an action
  void commit();  // records that snapshot when the action changed the draft
  void changed() { ++revision_; }

  Draft draft_;
  Draft before_;
  std::vector<Draft> undo_, redo_;
  std::uint64_t revision_ = 1;
  bool snap_ = false;
  double spacing_ = 1.0;
  Handle active_;
  Vec2 press_point_{0.0};
  double radius_ = 0.0;
  bool moved_ = false;   // the pointer left the press radius since the press
  bool closes_ = false;  // this press is on the open loop's first vertex
};

}  // namespace matmesh::viewer
