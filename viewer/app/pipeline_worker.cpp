// The medial axis worker thread (mat_worker.hpp).
#include "app/mat_worker.hpp"

#include <chrono>

namespace matmesh::viewer {

MatResult computeDomains(const MatRequest& request, const pipeline::Result* previous) {
  const auto t0 = std::chrono::steady_clock::now();
  MatResult r;
  r.revision = request.revision;
  r.curve_tolerance = request.curve_tolerance;
  r.threshold_angle_deg = request.threshold_angle_deg;
  pipeline::Params params;
  params.prepare.tolerances.curve = request.curve_tolerance;
  params.mat.threshold_angle_deg = request.threshold_angle_deg;
  params.until = pipeline::Stage::Mat;
  if (previous) {
    r.pipeline = std::make_shared<const pipeline::Result>(pipeline::rerun(*previous, params));
  } else {
    io::Drawing drawing;
    drawing.regions = request.regions;
    r.pipeline =
        std::make_shared<const pipeline::Result>(pipeline::run({request.name, std::move(drawing)}, params));
  }
  if (r.pipeline->error) r.error = r.pipeline->error->message;
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

MatWorker::MatWorker(std::function<void()> on_result)
    : on_result_(std::move(on_result)), thread_([this](std::stop_token stop) { run(stop); }) {}

MatWorker::~MatWorker() {
  thread_.request_stop();
  wake_.notify_all();
}

void MatWorker::submit(MatRequest request) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(request);
    done_.reset();  // an older result is no longer the newest
  }
  wake_.notify_all();
}

std::optional<MatResult> MatWorker::take() {
  std::lock_guard lock(mutex_);
  std::optional<MatResult> r = std::move(done_);
  done_.reset();
  return r;
}

bool MatWorker::busy() const {
  std::lock_guard lock(mutex_);
  return pending_.has_value() || running_;
}

void MatWorker::wait() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !pending_ && !running_; });
}

void MatWorker::run(std::stop_token stop) {
  std::unique_lock lock(mutex_);
  while (wake_.wait(lock, stop, [&] { return pending_.has_value(); })) {
    const MatRequest request = std::move(*pending_);
    pending_.reset();
    running_ = true;
    lock.unlock();
    const bool same_regions = last_ && last_revision_ == request.revision;
    MatResult result = computeDomains(request, same_regions ? last_.get() : nullptr);
    last_ = result.pipeline;
    last_revision_ = request.revision;
    lock.lock();
    running_ = false;
    const bool newest = !pending_;  // a request submitted meanwhile supersedes this result
    if (newest) done_ = std::move(result);
    idle_.notify_all();
    if (newest && on_result_) on_result_();
  }
}

}  // namespace matmesh::viewer
