// Colours of the viewer's layers: RGBA in [0, 1] as the shaders take them (the 8-bit screen values
// divided by 255, no colour management), and the default palette in one place so the layer panel, the
// tests and the renderer agree on what a layer looks like.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace matmesh::viewer {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;

  /// From 8-bit channels, the way colours are written in the palette and compared in pixel tests.
  static constexpr Color rgb8(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
    return {r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f};
  }
  bool operator==(const Color&) const = default;
};

/// The default colour of every layer. Boundary kinds differ so a glance tells lines, arcs and curves
/// apart (the MAT sees lines and arcs only, so curves stand out until they are approximated).
namespace palette {
inline constexpr Color kBackground = Color::rgb8(28, 30, 36);
inline constexpr Color kGrid = Color::rgb8(44, 48, 58);
inline constexpr Color kGridAxis = Color::rgb8(70, 76, 92);
inline constexpr Color kRegionFill = Color::rgb8(64, 110, 170, 90);
inline constexpr Color kLines = Color::rgb8(236, 236, 236);
inline constexpr Color kArcs = Color::rgb8(120, 220, 140);
inline constexpr Color kCurves = Color::rgb8(240, 150, 230);
inline constexpr Color kElementEnds = Color::rgb8(255, 190, 60);
inline constexpr Color kApproximation = Color::rgb8(90, 200, 255);
inline constexpr Color kHover = Color::rgb8(255, 230, 0);
inline constexpr Color kSelection = Color::rgb8(0, 200, 255);
inline constexpr Color kInvalid = Color::rgb8(240, 60, 50);
inline constexpr Color kDraft = Color::rgb8(250, 250, 250);
inline constexpr Color kDraftHandle = Color::rgb8(255, 140, 40);
// The stages of the medial axis: the burnt region and the offset contours at h, the event under the
// pointer, branch points by kind (paper Fig. 3), Voronoi edges, region boundaries and the maximal disc.
inline constexpr Color kBurnt = Color::rgb8(230, 110, 40, 110);
inline constexpr Color kContours = Color::rgb8(255, 170, 60);
inline constexpr Color kEvent = kHover;                      // hovered in the event list
inline constexpr Color kWhite = Color::rgb8(255, 255, 255);  // layers whose items carry their own colours
inline constexpr Color kInitial = Color::rgb8(170, 110, 255);
inline constexpr Color kIntermediate = Color::rgb8(255, 90, 170);
inline constexpr Color kFinal = Color::rgb8(230, 40, 40);
inline constexpr Color kVoronoiEdges = Color::rgb8(150, 150, 170);
inline constexpr Color kRegionEdges = Color::rgb8(200, 200, 210, 190);
inline constexpr Color kDisc = Color::rgb8(255, 255, 255, 200);
// The subdomains (paper 4.2.1): three- and four-sided ones, their edges and ribs, the branch points'
// projections (feet) on the boundary, and the outline of a subdomain a processing rule changed (4.2.2),
// by rule (ruleColor). The mesh's edges over its quality fill, and its worst triangle.
inline constexpr Color kThreeSided = Color::rgb8(235, 150, 70, 150);
inline constexpr Color kFourSided = Color::rgb8(80, 150, 230, 150);
inline constexpr Color kSubdomainEdges = Color::rgb8(225, 225, 235);
inline constexpr Color kRibs = Color::rgb8(150, 200, 255);
inline constexpr Color kProjections = Color::rgb8(255, 220, 90);
inline constexpr Color kMeshEdges = Color::rgb8(16, 18, 22, 150);
inline constexpr Color kWorstTriangle = Color::rgb8(255, 0, 255);
inline constexpr Color kRefine = Color::rgb8(0, 230, 255, 110);  // boundary a --refine-near target names
// The banner over the canvas that shows a reader's, the validator's or the medial axis engine's error.
inline constexpr Color kBanner = {0.35f, 0.08f, 0.08f, 0.92f};
}  // namespace palette

/// Four colour stops evenly over [0, 1], blended linearly; u is clamped; opaque.
inline Color rampColor(const Color (&stops)[4], double u) {
  const double x = std::clamp(u, 0.0, 1.0) * 3.0;
  const int i = std::min(int(x), 2);
  const float f = float(x - i);
  const Color a = stops[i], b = stops[i + 1];
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, 1.0f};
}

/// The colour of radius r as a fraction u = r / largest radius in [0, 1] (clamped): blue, green, yellow,
/// red, bright enough everywhere to read on the dark background.
inline Color radiusColor(double u) {
  constexpr Color stops[] = {Color::rgb8(50, 130, 255), Color::rgb8(40, 210, 150), Color::rgb8(250, 220, 40),
                             Color::rgb8(250, 70, 40)};
  return rampColor(stops, u);
}

/// The colour of a mesh quality as a fraction u in [0, 1] of its best value (clamped): red for a sliver,
/// orange, yellow, green for a well-shaped triangle (radius ratio 1, or a minimum angle of 60°).
inline Color qualityColor(double u) {
  constexpr Color stops[] = {Color::rgb8(220, 40, 40), Color::rgb8(245, 150, 40), Color::rgb8(240, 225, 60),
                             Color::rgb8(60, 190, 90)};
  return rampColor(stops, u);
}

/// The outline colour of a subdomain changed by a processing rule, by the rule's bit index (Rule's
/// order: merged short branch, merged narrow triangle, joined short elements, removed reflex region,
/// killed short branch).
inline constexpr int kRuleCount = 5;
inline Color ruleColor(int bit) {
  constexpr Color colors[kRuleCount] = {Color::rgb8(255, 80, 200), Color::rgb8(255, 60, 60),
                                        Color::rgb8(90, 255, 120), Color::rgb8(250, 250, 90),
                                        Color::rgb8(80, 220, 255)};
  return colors[std::clamp(bit, 0, kRuleCount - 1)];
}

/// A fill colour per boundary element for the Voronoi regions: hues a golden angle apart, so the
/// regions of neighbouring elements never look alike.
inline Color regionColor(int element, float alpha = 0.6f) {
  const double hue = std::fmod(element * 137.508, 360.0) / 60.0;
  const double s = 0.6, l = 0.55, c = (1 - std::abs(2 * l - 1)) * s;
  const double x = c * (1 - std::abs(std::fmod(hue, 2.0) - 1)), m = l - c / 2;
  const int sector = int(hue) % 6;
  const double rgb[6][3] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
  return {float(rgb[sector][0] + m), float(rgb[sector][1] + m), float(rgb[sector][2] + m), alpha};
}

}  // namespace matmesh::viewer
