// The medial axis off the frame loop: a worker thread runs the core's pipeline (pipeline.hpp: curve
// approximation, then the medial axis transform of paper 3.2-3.4) for the regions of the document while
// the window keeps drawing. One request runs at a time; a newer request replaces one still waiting, and
// the result of a request that was superseded while it ran is dropped, so the picture always ends on
// the newest parameters. A new threshold angle for the same document reruns the axis only.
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

struct MatRequest {
  std::uint64_t revision = 0;  // the document revision the regions come from
  std::string name;            // the document's, named in errors
  std::vector<Shape> regions;
  double curve_tolerance = 0.0;      // relative to each region's bounding-box diagonal
  double threshold_angle_deg = 0.0;  // MatParams::threshold_angle_deg
};

struct MatResult {
  std::uint64_t revision = 0;
  double curve_tolerance = 0.0, threshold_angle_deg = 0.0;
  /// The pipeline's results up to the medial axis, shared with the worker, which reruns from them.
  std::shared_ptr<const pipeline::Result> pipeline;
  std::string error;  // the pipeline's error line ("NAME: medial axis of region K: …"), else ""
  double ms = 0.0;    // wall time of the whole request

  /// One domain per region, in order (none when the preparation failed).
  const std::vector<MatDomain>& domains() const { return pipeline->regions; }
};

/// What the worker runs: the pipeline up to the medial axis on the request's regions (prepared again:
/// tidied, validated, curves approximated within the tolerance), at the threshold angle; from `previous`,
/// the pipeline's results for the same regions, only the stages whose parameters changed.
MatResult computeDomains(const MatRequest& request, const pipeline::Result* previous = nullptr);

class MatWorker {
 public:
  /// `on_result` is called on the worker thread when a result is ready (the window wakes its loop).
  explicit MatWorker(std::function<void()> on_result = {});
  ~MatWorker();
  MatWorker(const MatWorker&) = delete;
  MatWorker& operator=(const MatWorker&) = delete;

  /// Queues a request, replacing one that has not started.
  void submit(MatRequest request);
  /// The result of the newest request, once, when it is ready; never blocks.
  std::optional<MatResult> take();
  /// A request waits or runs.
  bool busy() const;
  /// Blocks until no request waits or runs (headless frames, tests).
  void wait();

 private:
  void run(std::stop_token stop);

  std::function<void()> on_result_;
  mutable std::mutex mutex_;
  std::condition_variable_any wake_, idle_;
  std::optional<MatRequest> pending_;
  std::optional<MatResult> done_;
  bool running_ = false;
  // The worker thread's own: the last result and the document revision it is of, rerun from.
  std::shared_ptr<const pipeline::Result> last_;
  std::uint64_t last_revision_ = 0;
  std::jthread thread_;  // last: stopped and joined before the members it uses go
};

}  // namespace matmesh::viewer
