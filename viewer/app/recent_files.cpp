// Recent files (recent_files.hpp).
#include "app/recent_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace matmesh::viewer {

namespace fs = std::filesystem;

RecentFiles::RecentFiles(std::string file) : file_(std::move(file)) {
  if (file_.empty()) return;
  std::ifstream in(file_);
  for (std::string line; std::getline(in, line) && paths_.size() < kMax;)
    if (!line.empty()) paths_.push_back(line);
}

void RecentFiles::add(const std::string& path) {
  std::error_code ec;
  const std::string abs = fs::absolute(path, ec).lexically_normal().string();
  const std::string key = ec ? path : abs;
  paths_.erase(std::remove(paths_.begin(), paths_.end(), key), paths_.end());
  paths_.insert(paths_.begin(), key);
  if (paths_.size() > kMax) paths_.resize(kMax);
  if (file_.empty()) return;
  fs::create_directories(fs::path(file_).parent_path(), ec);
  std::ofstream out(file_);
  for (const auto& p : paths_) out << p << "\n";
}

std::string RecentFiles::defaultFile() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return (fs::path(xdg) / "matmesh" / "recent-files.txt").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".config" / "matmesh" / "recent-files.txt").string();
  return "";
}

}  // namespace matmesh::viewer
