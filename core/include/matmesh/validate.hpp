// Validation of shapes before the MAT: a shape that passes never makes a later stage fail.
#pragma once

#include <matmesh/shape.hpp>

#include <string>
#include <vector>

namespace matmesh {

/// Tolerances relative to the bounding-box diagonal of the input (DESIGN.md).
struct Tolerances {
  double gap = 1e-6;       // the join tolerance: end points closer are joined, elements shorter are
                           // dropped by tidy, loops closer touch
  double zero = 1e-9;      // degenerate: shorter elements, smaller radii (and areas below its square)
  double curve = 1e-4;     // curve approximation (approximate.hpp's kDefaultCurveTolerance)
  bool operator==(const Tolerances&) const = default;
};

/// Where in a shape a problem is: loop -1 is "the shape", 0 the outer loop, k > 0 hole k (1-based in
/// words: "hole 1" is holes[0]). In `validateLoops` results, loop k is "loop k+1" of the list.
struct Issue {
  enum class Severity { Warning, Error };
  Severity severity = Severity::Error;
  int loop = -1;
  int element = -1;
  std::string what;
  int other_loop = -1;     // second party of a crossing, when there is one
  int other_element = -1;
  bool loose = false;      // true: from validateLoops, loops named "loop k"
  std::string where() const;       // e.g. "outer loop, element 3" or "hole 2, element 1"
  std::string message() const;     // "what, where"
};

/// Checks a shape: finite coordinates, coordinates representable at the tolerances (not too large, not
/// too tiny), closed loops, no zero-length elements, no degenerate loop (one that has fewer than three
/// elements longer than tol.gap, or two with an arc or a curve), no self-intersecting loop, no loops
/// crossing or touching each other (within tol.gap), every hole inside the outer loop and outside the
/// other holes, nonzero area. Two elements of a loop with only elements no longer than tol.gap between
/// them are adjacent in effect; adjacent elements may come within the tolerance of each other near their
/// common vertex: within 16 tol.gap of it, and at a sharp corner or a cusp as far out as both stay within
/// the tolerance of the other before parting (touching there, not crossing: curves that cross there,
/// however closely, are a self-intersection).
/// Zero-length elements and small gaps are errors here: run `tidy` first. Runs in about O(n log n) for
/// n elements, via a grid over element boxes, or a sweep line where long lines crowd it.
std::vector<Issue> validate(const Shape& shape, const Tolerances& tol = {});

/// The loop-level checks of `validate` on loose loops (before they are sorted into regions): finite,
/// closed, no zero-length elements, no self-intersection, no two loops crossing or touching. `diagonal`
/// is the absolute length the relative tolerances scale (the whole drawing's bounding-box diagonal).
/// Issue::loop indexes `loops`.
std::vector<Issue> validateLoops(const std::vector<Loop>& loops, double diagonal, const Tolerances& tol = {});

/// Tidies a shape before validation: drops elements shorter than the join tolerance tol.gap·diagonal
/// (a run of them only while it stays within the tolerance of where it began; a loop of nothing but
/// short elements is left whole for validate to reject) and closes the joints their drop leaves and
/// those whose gap is within the tolerance exactly, with joinEnds (arc end points stay on their circles).
/// Returns a warning per dropped element.
std::vector<Issue> tidy(Shape& shape, const Tolerances& tol = {});

/// The same for loose loops (Issue::loose set).
std::vector<Issue> tidy(std::vector<Loop>& loops, double diagonal, const Tolerances& tol = {});

bool hasErrors(const std::vector<Issue>& issues);

/// The message of the first error among issues, or "" when there is none.
std::string firstError(const std::vector<Issue>& issues);

}  // namespace matmesh
