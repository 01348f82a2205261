// Subcommands of the matmesh tool; each registers itself on the CLI11 app and records its exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace matmesh::cli {

void addInfo(CLI::App& app);

/// Exit code of the subcommand that ran (0, or 1 after an input error was printed).
int exitCode();
void setExitCode(int code);

}  // namespace matmesh::cli
