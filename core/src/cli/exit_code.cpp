// Exit codes and the one-line error report shared by the subcommands (commands.hpp).
#include "commands.hpp"

#include <matmesh/io.hpp>

#include <iostream>

namespace matmesh::cli {
namespace {

int g_exit_code = 0;

}  // namespace

int exitCode() { return g_exit_code; }
void setExitCode(int code) { g_exit_code = code; }

void reportingErrors(const std::string& input, const std::function<void()>& run) {
  try {
    run();
  } catch (const io::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    setExitCode(1);
  } catch (const std::exception& e) {
    std::cerr << "error: " << input << ": internal error: " << e.what() << "\n";
    setExitCode(1);
  }
}

bool report(const pipeline::Result& r) {
  for (const std::string& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (r.ok()) return true;
  std::cerr << "error: " << r.error->message << "\n";
  setExitCode(1);
  return false;
}

}  // namespace matmesh::cli
