// The pipeline of DESIGN.md ("Data flows one way"): file → Shape → MedialAxis → Decomposition → Mesh, the
// one chain the command-line tool, the viewer's worker, the fuzzers, the benchmarks and the tests drive.
// Each stage is a function of the previous stage's result and its own parameters:
//
//   Prepare    read the file (or take a drawing already read), tidy, validate, sort loose loops into
//              regions, normalise, approximate free-form curves by lines and arcs (paper 3.2);
//   Mat        the medial axis transform of every region (section 3, Algorithm 1);
//   Decompose  three- and four-sided subdomains (4.2.1, 4.2.2);
//   Mesh       the fine triangle mesh (4.2.3, 4.2.4), or the coarse mesh of the subdomains.
//
// Every stage's result is kept, per region, with its time. `rerun` recomputes from the first stage whose
// parameters changed and keeps the results before it. Bad input never throws: the result carries one
// Error naming the file, the stage and the place, and the stages after it are not run.
#pragma once

#include <matmesh/approximate.hpp>
#include <matmesh/decompose.hpp>
#include <matmesh/io.hpp>
#include <matmesh/mat.hpp>
#include <matmesh/mesh.hpp>
#include <matmesh/validate.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace matmesh::pipeline {

enum class Stage { Prepare, Mat, Decompose, Mesh };
constexpr int kStageCount = 4;
/// "prepare", "mat", "decompose", "mesh".
const char* stageName(Stage s);

/// Parameters of the preparation stage: `tolerances.gap` and `.zero` for tidy and validate,
/// `tolerances.curve` for the curve approximation (all relative to the bounding-box diagonal).
struct PrepareParams {
  Tolerances tolerances;
  bool operator==(const PrepareParams&) const = default;
};

/// What the mesh stage makes.
struct OutputParams {
  // The subdomains as second-order cells (coarseMesh) instead of the fine mesh; they are then made
  // without the processing rules (DecomposeParams::merge_narrow), so a change re-runs from Decompose.
  bool coarse = false;
  bool operator==(const OutputParams&) const = default;
};

/// Every parameter, grouped by the stage it belongs to.
struct Params {
  PrepareParams prepare;
  MatParams mat;
  DecomposeParams decompose;
  MeshParams mesh;
  OutputParams output;  // belongs to the mesh stage (and, for `coarse`, to the decomposition)
  /// The last stage to run (`matmesh mat` and the viewer's axis stages stop at Mat).
  Stage until = Stage::Mesh;
};

/// The first stage whose parameters differ between a and b (`until` aside), or nothing.
std::optional<Stage> firstChangedStage(const Params& a, const Params& b);

/// What the pipeline starts from: the file `file` (read by its extension), or, when `drawing` is given,
/// what a reader returned for it (the fuzzers' bytes, the viewer's document). `file` names the input in
/// every message either way.
struct Source {
  std::string file;
  std::optional<io::Drawing> drawing = std::nullopt;
};

/// Wall time of each stage, in seconds. A region's own times leave `read` at 0 (the file is read once).
struct StageSeconds {
  double read = 0.0, prepare = 0.0, mat = 0.0, decompose = 0.0, mesh = 0.0;
};

/// The results of every stage for one region of the input (regions in the order the reader gives them).
/// A field is empty until its stage has run.
struct Region {
  Shape input;  // the region as read: tidied, validated, normalised; curves kept
  Shape shape;  // curves approximated by lines and arcs, normalised: what the MAT sees, the loops the
                // axis's elements refer to
  MedialAxis axis;
  Decomposition decomposition;
  Mesh mesh;          // the fine mesh (OutputParams::coarse false)
  CoarseMesh coarse;  // the coarse mesh (OutputParams::coarse true)
  StageSeconds seconds;
};

/// Why a run stopped: bad input, or a stage that could not finish a region.
struct Error {
  Stage stage = Stage::Prepare;
  std::string file;
  int region = -1;   // index in Result::regions; -1 when the problem is not one region's (a reader's)
  std::string what;  // what and where, as the stage says it (a reader's message without the file, an
                     // Issue's message, MedialAxis::error, …)
  /// The one line `matmesh` prints after "error: ": "FILE: what, where", e.g.
  /// "FILE: medial axis of region 2: …", "FILE: region 1 approximated by arcs: …",
  /// "FILE: hole 1, element 3: … of region 2".
  std::string message;
  bool operator==(const Error&) const = default;
};

struct Result {
  Source source;
  Params params;  // what the stages were computed with
  std::vector<Region> regions;
  std::vector<std::string> warnings;  // "FILE: …" (elements dropped by tidy, …)
  std::optional<Error> error;
  /// How many stages (from Prepare on) are complete for every region.
  int stages_done = 0;
  /// Which run computed each stage's results: 1 for `run`, one more for each `rerun` after it; 0 for a
  /// stage not computed. A stage whose results a rerun kept keeps its number.
  unsigned run_id = 0;
  std::array<unsigned, kStageCount> computed_by{};
  StageSeconds seconds;  // over all regions, `read` included

  bool ok() const { return !error.has_value(); }
  bool has(Stage s) const { return static_cast<int>(s) < stages_done; }
};

/// Runs the stages from Prepare to `params.until`, stopping at the first error.
Result run(Source source, const Params& params = {});

/// The same from the results of an earlier run: the stages before the first one whose parameters
/// changed (or the first one `previous` had not completed) are kept as they are, the later ones up to
/// `params.until` recomputed, those after it dropped. The kept results are moved out of an rvalue and
/// copied from anything else (only the kept ones: a result shared with a viewer stays as it is).
Result rerun(Result&& previous, const Params& params);
Result rerun(const Result& previous, const Params& params);

/// The curve approximation of the preparation stage: every curve of a valid region replaced by lines and
/// arcs within `tol.curve` (relative to its diagonal) by approximateCurves, ten times finer while the arcs
/// of a spike or a gap narrower than the tolerance cross or touch (validate with `tol`), down to
/// kMinRefinedTolerance, so that a valid region stays valid. `issues` gets what validate finds in the
/// result (curves crossing or touching within the join tolerance stay invalid however finely
/// approximated). A region without curves is returned as it is, unchecked.
Shape approximateValid(const Shape& region, const Tolerances& tol, std::vector<Issue>& issues);

/// The finest tolerance approximateValid refines to, relative to the region's bounding-box diagonal.
constexpr double kMinRefinedTolerance = 1e-8;

}  // namespace matmesh::pipeline
