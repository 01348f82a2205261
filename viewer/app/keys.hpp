// Key indices for ImGui 1.86's io.KeysDown, which holds the platform's own key codes: the viewer uses
// GLFW's (letters and digits are their ASCII upper-case codes), and the headless platform fills the
// same indices, so the app itself needs no GLFW header.
#pragma once

namespace matmesh::viewer::key {
inline constexpr int kEscape = 256;
inline constexpr int kEnter = 257;
inline constexpr int kTab = 258;
inline constexpr int kBackspace = 259;
inline constexpr int kDelete = 261;
inline constexpr int kRight = 262;
inline constexpr int kLeft = 263;
inline constexpr int kSpace = ' ';
inline constexpr int kF1 = 290;
inline constexpr int kKeypadEnter = 335;
inline constexpr int kMinus = '-';
inline constexpr int kEqual = '=';
}  // namespace matmesh::viewer::key
