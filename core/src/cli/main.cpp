// The matmesh command-line tool: `matmesh info|mat|mesh ...` (DESIGN.md, "Contracts").
// Exit codes: 0 success, 1 bad input (one line "error: FILE: what, where"), 2 bad usage.
#include "commands.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"matmesh: medial-axis based planar mesh generation"};
  app.require_subcommand(1);
  matmesh::cli::addInfo(app);
  matmesh::cli::addMat(app);
  matmesh::cli::addMesh(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return matmesh::cli::exitCode();
}
