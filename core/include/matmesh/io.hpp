// Readers and writers (the only place that touches files). Each reader gives loops or regions or throws
// io::Error with one line "FILE: what, where" (line or byte of the file, or loop and element).
#pragma once

#include <matmesh/shape.hpp>
#include <matmesh/validate.hpp>

#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace matmesh::io {

/// Bad input or an I/O failure; what() is "FILE: what, where" (the CLI prefixes "error: ").
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What a reader found: closed loops (any orientation) and how they nest into regions. JSON input
/// states its regions explicitly and fills `regions` instead of `loops`.
struct Drawing {
  std::vector<Loop> loops;
  FillRule fill_rule = FillRule::EvenOdd;
  std::vector<Shape> regions;
  std::vector<std::string> warnings;
  /// Optional, one per loop: where the loop is in the file ("path at line 12"); errors then name it.
  std::vector<std::string> loop_origins;
};

/// The per-format readers. `name` is the file name used in messages; `text` the file's bytes.
Drawing readJson(std::string_view text, const std::string& name);
Drawing readPoly(std::string_view text, const std::string& name, const Tolerances& tol = {});
Drawing readSvg(std::string_view text, const std::string& name, const Tolerances& tol = {});
Drawing readDxf(std::string_view text, const std::string& name, const Tolerances& tol = {});

/// Chains loose elements (any direction) into closed loops, joining end points closer than `gap`
/// (absolute; transitively, through other end points) and snapping them together exactly with joinEnds.
/// An element whose two ends join and that is no longer than 2·gap (it fits within the gap of one
/// point) is degenerate: it is dropped, with a warning in `warnings` when given. Throws
/// Error("NAME: open loop, …") when a chain does not close, naming the dangling end point; elements
/// that branch (three ends at a point) are an error. `origins`, when given, has one entry per element
/// saying where it came from in the file (e.g. "LINE at line 120"); errors and warnings then name it.
std::vector<Loop> chainLoops(std::vector<Element> elements, double gap, const std::string& name,
                             const std::vector<std::string>* origins = nullptr,
                             std::vector<std::string>* warnings = nullptr);

/// Reads a file by its extension (.json .poly .svg .dxf, any case) with the reader of that format. Throws
/// Error for a file that cannot be read, is empty, has another extension or does not parse. Tidying,
/// validation and sorting loops into regions are the preparation stage's (pipeline.hpp).
Drawing readDrawing(const std::string& path, const Tolerances& tol = {});

/// Writes regions in the project's JSON format (README, "The JSON shape format").
void writeJson(std::ostream& out, const std::vector<Shape>& regions);
/// The same to the file `path`, whole or not at all (writeFile); throws Error("PATH: cannot write …").
void writeJsonFile(const std::string& path, const std::vector<Shape>& regions);

/// Whole file as bytes; throws Error("PATH: cannot open …").
std::string readFile(const std::string& path);

/// Writes `text` to `path` through a temporary file (`path` + ".part") renamed into place, so a failure
/// leaves no half-written file; throws Error("PATH: cannot write …").
void writeFile(const std::string& path, const std::string& text);

/// The same with the text that `write` puts on the temporary file's stream (nothing held in memory); an
/// exception from `write` removes the temporary file and is rethrown.
void writeStreamedFile(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace matmesh::io
