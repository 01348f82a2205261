// Colours of the viewer's layers: RGBA in [0, 1] as the shaders take them (the 8-bit screen values
// divided by 255, no colour management), and the default palette in one place so the layer panel, the
// tests and the renderer agree on what a layer looks like.
#pragma once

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
}  // namespace palette

}  // namespace matmesh::viewer
