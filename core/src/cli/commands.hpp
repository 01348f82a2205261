// Subcommands of the matmesh tool; each registers itself on the CLI11 app and records its exit code.
#pragma once

#include <matmesh/pipeline.hpp>

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace matmesh::cli {

void addInfo(CLI::App& app);
void addMat(CLI::App& app);
void addMesh(CLI::App& app);

/// Exit code of the subcommand that ran (0, or 1 after an input error was printed).
int exitCode();
void setExitCode(int code);

/// Runs a subcommand on `input`: an input error becomes its one `error:` line and exit code 1, and so
/// does any other exception (a bug, not bad input, but never a crash).
void reportingErrors(const std::string& input, const std::function<void()>& run);

/// Prints a pipeline result's warnings (`warning: …`) and, when it failed, its one `error:` line, setting
/// exit code 1. Returns whether it succeeded.
bool report(const pipeline::Result& r);

}  // namespace matmesh::cli
