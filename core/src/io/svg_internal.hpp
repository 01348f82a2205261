// Internal to the SVG reader (svg.cpp, svg_outline.cpp, svg_syntax.cpp): affine maps, the outline
// builder that turns SVG drawing commands into boundary elements, and the attribute micro-syntaxes
// (path data, transform lists, number lists, lengths) of SVG 1.1 sections 7, 8, 9 and appendix F.6.
#pragma once

#include <matmesh/curves.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace matmesh::io::svg {

/// SVG's matrix(a b c d e f): x' = a·x + c·y + e, y' = b·x + d·y + f.
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  Vec2 applyLinear(Vec2 v) const { return {a * v.x + c * v.y, b * v.x + d * v.y}; }
  /// The determinant of the linear part divided by its largest entry squared: the same sign, and zero
  /// only for a singular map, even where the determinant itself would underflow (scale(1e-200)).
  double normalizedDet() const;
  bool finite() const;
  /// The map that applies `r` first, then this one (SVG's "A B" in a transform list is A * B).
  Affine operator*(const Affine& r) const;
};

/// A syntax or geometry problem inside one attribute value; `column` is 1-based inside the value, 0
/// when the problem has no position (the caller adds the file, line and attribute name).
struct SyntaxError {
  std::string what;
  size_t column = 0;
};

/// One subpath in matmesh coordinates: elements chained exactly (each start is the previous end),
/// `closed` when the data said Z. `column` is where its moveto is in the `d` attribute (0 for shapes
/// such as rect, which are always closed).
struct Subpath {
  std::vector<Element> elements;
  bool closed = false;
  size_t column = 0;
};

/// Receives SVG drawing commands in user coordinates (absolute, smooth and relative forms already
/// resolved by the caller) and emits elements mapped by `map` into `out`. Throws SyntaxError (at the
/// column last given to `at`) when a mapped coordinate is not finite.
class OutlineBuilder {
 public:
  OutlineBuilder(const Affine& map, std::vector<Subpath>& out) : map_(map), out_(out) {}

  /// Column of the command being drawn, for error messages and for the subpaths it starts.
  void at(size_t column) { column_ = column; }
  void moveTo(Vec2 p);
  void lineTo(Vec2 p);
  void quadTo(Vec2 c, Vec2 p);
  void cubicTo(Vec2 c1, Vec2 c2, Vec2 p);
  /// SVG elliptical arc to p (F.6.5, with the radius correction of F.6.6); `rotation_deg` in degrees.
  void arcTo(double rx, double ry, double rotation_deg, bool large_arc, bool sweep, Vec2 p);
  /// Z: the current point returns to the subpath's start. The closing line (or the snap of a tiny gap)
  /// is added by the reader once the whole drawing's size is known.
  void close();
  /// A closed subpath of one element: the ellipse c + cos θ·(rx, 0) + sin θ·(0, ry), θ from 0 to 2π
  /// (an Arc when it maps to a circle, a rational curve otherwise).
  void ellipse(Vec2 c, double rx, double ry);
  /// The current point in user coordinates.
  Vec2 current() const { return cur_; }

 private:
  void beginIfNeeded();
  Vec2 mapped(Vec2 p) const;
  void emit(Element e, Vec2 end_user, Vec2 end_mapped);

  Affine map_;
  std::vector<Subpath>& out_;
  size_t column_ = 0;
  bool open_ = false;          // a subpath is being drawn
  Vec2 start_{0.0}, cur_{0.0};  // user coordinates of the subpath start and the current point
  Vec2 start_mapped_{0.0};     // the subpath's first point in matmesh coordinates
  Vec2 cur_mapped_{0.0};       // exactly the end point of the last element (or the mapped start)
};

/// Text quoted in a message, cut to 40 characters so that a message stays short on any input.
std::string excerpt(std::string_view s);

/// Parses SVG path data (SVG 1.1, 8.3, grammar in 8.3.9) and drives `b`: every command, absolute and
/// relative, implicit repeats, compact numbers and arc flags. Linear in the length of `d`.
void parsePathData(std::string_view d, OutlineBuilder& b);

/// Parses a transform list (SVG 1.1, 7.6): matrix, translate, scale, rotate (with a centre), skewX,
/// skewY, separated by whitespace or commas; the result applies the rightmost transform first.
Affine parseTransform(std::string_view s);

/// Parses a list of numbers separated by whitespace and/or commas (the `points` attribute).
std::vector<double> parseNumberList(std::string_view s);

/// Parses an SVG length: a number with an optional absolute unit (px, pt, pc, mm, cm, in), converted
/// to user units at the CSS 96 per inch. Percentages and font-relative units are rejected.
double parseLength(std::string_view s);

}  // namespace matmesh::io::svg
