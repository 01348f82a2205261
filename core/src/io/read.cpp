// Reading a file by extension, chaining loose elements into loops, and the load pipeline
// (read → drop zero-length → validate loops → regions → validate regions).
#include <matmesh/io.hpp>

#include <fstream>
#include <sstream>

namespace matmesh::io {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  return ss.str();
}

}  // namespace matmesh::io
