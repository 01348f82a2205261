// Shape files on disk: which names the readers take, and folder listings for the samples menu and the
// file panel.
#pragma once

#include <string>
#include <vector>

namespace matmesh::viewer {

/// True for the extensions io::readDrawing reads (.json .svg .dxf .poly, any case).
bool isShapeFile(const std::string& path);

/// Shape files directly in `dir`, sorted by name; empty when the folder does not exist.
std::vector<std::string> listShapeFiles(const std::string& dir);

/// Sub-folders of `dir` (hidden ones left out), sorted by name.
std::vector<std::string> listFolders(const std::string& dir);

}  // namespace matmesh::viewer
