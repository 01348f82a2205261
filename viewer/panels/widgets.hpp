// Small drawing helpers the panels share: a colour as ImGui takes it, and a horizontal colour bar with
// its end values, the legend of a layer coloured by a value (radius, length scale, quality).
#pragma once

#include <imgui.h>

#include "scene/color.hpp"

namespace matmesh::viewer {

inline ImU32 toU32(Color c) { return ImGui::ColorConvertFloat4ToU32({c.r, c.g, c.b, c.a}); }

/// A bar the width of the panel blending ramp(0) … ramp(1), with `left` and `right` under its ends.
void colorBar(Color (*ramp)(double), const char* left, const char* right);

}  // namespace matmesh::viewer
