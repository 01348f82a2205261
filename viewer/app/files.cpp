// Shape files and folder listings (files.hpp).
#include "app/files.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace matmesh::viewer {

namespace fs = std::filesystem;

bool isShapeFile(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".json" || ext == ".svg" || ext == ".dxf" || ext == ".poly";
}

namespace {

template <class Keep>
std::vector<std::string> list(const std::string& dir, Keep keep) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec))
    if (keep(*it)) out.push_back(it->path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::string> listShapeFiles(const std::string& dir) {
  return list(dir, [](const fs::directory_entry& e) {
    std::error_code ec;
    return e.is_regular_file(ec) && isShapeFile(e.path().string());
  });
}

std::vector<std::string> listFolders(const std::string& dir) {
  return list(dir, [](const fs::directory_entry& e) {
    std::error_code ec;
    return e.is_directory(ec) && e.path().filename().string().rfind('.', 0) != 0;
  });
}

}  // namespace matmesh::viewer
