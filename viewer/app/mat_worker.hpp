// The medial axis off the frame loop: a worker thread runs the core's curve approximation and
// computeMedialAxis (paper 3.2-3.4) for each region of the document while the window keeps drawing.
// One request runs at a time; a newer request replaces one still waiting, and the result of a request
// that was superseded while it ran is dropped, so the picture always ends on the newest parameters.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <matmesh/shape.hpp>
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
  std::vector<Shape> regions;
  double curve_tolerance = 0.0;      // relative to each region's bounding-box diagonal
  double threshold_angle_deg = 0.0;  // MatParams::threshold_angle_deg
};

struct MatResult {
  std::uint64_t revision = 0;
  double curve_tolerance = 0.0, threshold_angle_deg = 0.0;
  std::vector<MatDomain> domains;  // one per region, in order
  std::string error;               // "region K: …" for the first region whose axis failed, else ""
  double ms = 0.0;                 // wall time of the whole request
};

/// What the worker runs: every region normalised, its curves approximated within the tolerance, and its
/// medial axis at the threshold angle.
MatResult computeDomains(const MatRequest& request);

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
  std::jthread thread_;  // last: stopped and joined before the members it uses go
};

}  // namespace matmesh::viewer
