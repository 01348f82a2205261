// The recent-files list of the File menu: most recent first, kept in a text file (one path a line) so
// it survives restarts. Without a file (headless runs, tests) it lives only in memory.
#pragma once

#include <string>
#include <vector>

namespace matmesh::viewer {

class RecentFiles {
 public:
  static constexpr size_t kMax = 12;

  /// Reads `file` if it exists; "" keeps the list in memory only.
  explicit RecentFiles(std::string file = "");
  /// Moves `path` (made absolute) to the front and saves the list; a failed save is not an error (the
  /// list is a convenience), so it is silent.
  void add(const std::string& path);
  const std::vector<std::string>& paths() const { return paths_; }

  /// $XDG_CONFIG_HOME/matmesh/recent-files.txt, else ~/.config/matmesh/recent-files.txt, else "".
  static std::string defaultFile();

 private:
  std::string file_;
  std::vector<std::string> paths_;
};

}  // namespace matmesh::viewer
