// The pipeline off the frame loop: a worker thread runs the core's pipeline (pipeline.hpp: preparation,
// the medial axis transform of paper section 3, the subdomains of 4.2.1-4.2.2, the fine mesh of
// 4.2.3-4.2.4) for the regions of the document, up to the stage the viewer shows, while the window keeps
// drawing. One request runs at a time; a newer request replaces one still waiting, and the result of a
// request that was superseded while it ran is dropped, so the picture always ends on the newest
// parameters. A request for the same document reruns only from the first stage whose parameters changed
// (pipeline::rerun). A run that fails delivers its error with the last good result of the same document,
// which stays on show.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <matmesh/pipeline.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "scene/mat_domain.hpp"

namespace matmesh::viewer {

struct PipelineRequest {
  std::uint64_t revision = 0;  // the document revision the regions come from
  std::string name;            // the document's, named in errors
  std::vector<Shape> regions;  // a drawing's regions, prepared again (tidied, validated, curves approximated)
  /// A file's preparation (pipeline::run of the file up to Prepare, as `matmesh mesh` starts): the run
  /// goes on from it instead of from `regions`, so its mesh is the command line's, byte for byte.
  std::shared_ptr<const pipeline::Result> prepared;
  pipeline::Params params;  // `until` is the last stage to run
  /// Also the decomposition without the processing rules (DecomposeParams::merge_narrow false, as the
  /// coarse mesh makes it), when `params.until` reaches the decomposition.
  bool before_rules = false;
};

struct PipelineResult {
  std::uint64_t revision = 0;
  /// The results on show, shared with the worker, which reruns from them: the newest run's, or, when it
  /// failed, the last good run's of the same document (`kept`); the failed run's when there is none.
  std::shared_ptr<const pipeline::Result> pipeline;
  /// The decomposition without the processing rules (request.before_rules), else null.
  std::shared_ptr<const pipeline::Result> before;
  std::string error;  // the newest run's error line ("NAME: medial axis of region K: …"), else ""
  bool kept = false;  // the newest run failed and `pipeline` is an earlier good one
  double ms = 0.0;    // wall time of the whole request

  const pipeline::Params& params() const { return pipeline->params; }
  /// One domain per region, in order (none when the preparation failed).
  const std::vector<MatDomain>& domains() const { return pipeline->regions; }
};

/// What the worker runs for a request: from `previous` (the pipeline's results for the same document)
/// only the stages whose parameters changed, else from the request's preparation or regions.
std::shared_ptr<const pipeline::Result> runPipeline(const PipelineRequest& request,
                                                    const pipeline::Result* previous = nullptr);
/// The decomposition of `r` without the processing rules, the stages before it kept.
std::shared_ptr<const pipeline::Result> withoutRules(const pipeline::Result& r);

class PipelineWorker {
 public:
  /// `on_result` is called on the worker thread when a result is ready (the window wakes its loop).
  explicit PipelineWorker(std::function<void()> on_result = {});
  ~PipelineWorker();
  PipelineWorker(const PipelineWorker&) = delete;
  PipelineWorker& operator=(const PipelineWorker&) = delete;

  /// Queues a request, replacing one that has not started.
  void submit(PipelineRequest request);
  /// The result of the newest request, once, when it is ready; never blocks.
  std::optional<PipelineResult> take();
  /// A request waits or runs.
  bool busy() const;
  /// Blocks until no request waits or runs (headless frames, tests).
  void wait();

 private:
  void run(std::stop_token stop);
  PipelineResult compute(const PipelineRequest& request);

  std::function<void()> on_result_;
  mutable std::mutex mutex_;
  std::condition_variable_any wake_, idle_;
  std::optional<PipelineRequest> pending_;
  std::optional<PipelineResult> done_;
  bool running_ = false;
  // The worker thread's own, for one document revision: the newest result (rerun from, failed or
  // not) and the last good one (shown when a newer run fails).
  std::shared_ptr<const pipeline::Result> last_, last_good_;
  std::uint64_t last_revision_ = 0;
  std::jthread thread_;  // last: stopped and joined before the members it uses go
};

}  // namespace matmesh::viewer
