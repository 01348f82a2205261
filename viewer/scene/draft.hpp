// The draw mode's model: loops of vertices joined by straight or bent edges, the way a person draws
// them, and the check that turns a draft into regions through the core's validator and region
// assembly, so a drawn shape is exactly what a file with the same loops would load as. Edges carry a
// DXF bulge (tan(sweep/4), > 0 counter-clockwise), which the core turns into exact arcs.
#pragma once

#include <matmesh/shape.hpp>
#include <matmesh/validate.hpp>
#include <string>
#include <vector>

namespace matmesh::viewer {

struct DraftLoop {
  std::vector<Vec2> points;
  std::vector<double> bulges;  // one per point: edge i runs from points[i] to the next point
  bool closed = false;         // while open, the last bulge is unused

  size_t edgeCount() const;
  /// Edge i as a core element: a Line for bulge 0, else Arc::fromBulge.
  Element edge(size_t i) const;
  /// The point halfway along edge i (on the arc for a bent edge): where its bend handle sits.
  Vec2 edgeMiddle(size_t i) const;
  bool operator==(const DraftLoop&) const = default;
};

/// Loops in drawing order; only the last may be open (the one being drawn).
struct Draft {
  std::vector<DraftLoop> loops;
  bool operator==(const Draft&) const = default;
};

/// Largest |bulge| a drag can give (a 350° arc): beyond it the arc's centre runs away numerically.
constexpr double kMaxBulge = 11.43;

/// The bulge of the arc from a to b through `middle`, which is taken as the arc's midpoint: its signed
/// distance s from the chord (positive on the chord's right) gives bulge = 2s/|b - a|, clamped to
/// ±kMaxBulge. Zero when a == b.
double bulgeThrough(Vec2 a, Vec2 b, Vec2 middle);

/// The draft of regions made of lines and arcs (approximate curves first): one loop per region loop,
/// full circles split into two half arcs so every edge has two distinct vertices.
Draft draftFromRegions(const std::vector<Shape>& regions);

/// What the validator says about a draft.
struct DraftCheck {
  std::vector<Shape> regions;  // the valid, normalised regions; empty while there is a problem
  std::string problem;         // the validator's first finding ("what, where"), "" when valid
  int loop = -1;               // draft loop and edge the problem names, -1 when it names none
  int edge = -1;
  std::string note;  // a hint that is not a problem, e.g. that no loop is closed yet
};

/// Closed loops go through io's steps for loose loops: validateLoops (errors and warnings both count:
/// a zero-length edge in a drawing is a slip of the mouse), assembleRegions (even-odd nesting: a loop
/// inside another is a hole) and validate per region.
DraftCheck checkDraft(const Draft& draft, const Tolerances& tol = {});

}  // namespace matmesh::viewer
