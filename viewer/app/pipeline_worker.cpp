// The pipeline's worker thread (pipeline_worker.hpp).
#include "app/pipeline_worker.hpp"

#include <chrono>

namespace matmesh::viewer {

std::shared_ptr<const pipeline::Result> runPipeline(const PipelineRequest& request,
                                                    const pipeline::Result* previous) {
  if (previous) return std::make_shared<const pipeline::Result>(pipeline::rerun(*previous, request.params));
  if (request.prepared)
    return std::make_shared<const pipeline::Result>(pipeline::rerun(*request.prepared, request.params));
  io::Drawing drawing;
  drawing.regions = request.regions;
  return std::make_shared<const pipeline::Result>(
      pipeline::run({request.name, std::move(drawing)}, request.params));
}

std::shared_ptr<const pipeline::Result> withoutRules(const pipeline::Result& r) {
  pipeline::Params params = r.params;
  params.decompose.merge_narrow = false;
  params.until = pipeline::Stage::Decompose;
  return std::make_shared<const pipeline::Result>(pipeline::rerun(r, params));
}

PipelineWorker::PipelineWorker(std::function<void()> on_result)
    : on_result_(std::move(on_result)), thread_([this](std::stop_token stop) { run(stop); }) {}

PipelineWorker::~PipelineWorker() {
  thread_.request_stop();
  wake_.notify_all();
}

void PipelineWorker::submit(PipelineRequest request) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(request);
    done_.reset();  // an older result is no longer the newest
  }
  wake_.notify_all();
}

std::optional<PipelineResult> PipelineWorker::take() {
  std::lock_guard lock(mutex_);
  std::optional<PipelineResult> r = std::move(done_);
  done_.reset();
  return r;
}

bool PipelineWorker::busy() const {
  std::lock_guard lock(mutex_);
  return pending_.has_value() || running_;
}

void PipelineWorker::wait() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !pending_ && !running_; });
}

PipelineResult PipelineWorker::compute(const PipelineRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!last_ || last_revision_ != request.revision) last_.reset(), last_good_.reset();
  PipelineResult r;
  r.revision = request.revision;
  last_ = runPipeline(request, last_.get());
  last_revision_ = request.revision;
  if (last_->ok()) last_good_ = last_;
  r.kept = !last_->ok() && last_good_;
  r.pipeline = r.kept ? last_good_ : last_;
  if (last_->error) r.error = last_->error->message;
  if (request.before_rules && r.pipeline->has(pipeline::Stage::Decompose))
    r.before = withoutRules(*r.pipeline);
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void PipelineWorker::run(std::stop_token stop) {
  std::unique_lock lock(mutex_);
  while (wake_.wait(lock, stop, [&] { return pending_.has_value(); })) {
    const PipelineRequest request = std::move(*pending_);
    pending_.reset();
    running_ = true;
    lock.unlock();
    PipelineResult result = compute(request);
    lock.lock();
    running_ = false;
    const bool newest = !pending_;  // a request submitted meanwhile supersedes this result
    if (newest) done_ = std::move(result);
    idle_.notify_all();
    if (newest && on_result_) on_result_();
  }
}

}  // namespace matmesh::viewer
