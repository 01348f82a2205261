// One measurement in a forked child: the child builds its own input, times only the algorithm and reads
// the peak resident set size, so that the memory it reports belongs to that algorithm alone and no
// measurement inherits the heap of an earlier one.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace matmesh::bench {

/// Handed to the body running in the child: call start() right before the timed algorithm and stop()
/// right after it; everything else (input generation, conversion, destruction) is outside.
class Probe {
 public:
  /// Records the resident set as the baseline, resets the peak to it (/proc/self/clear_refs "5"), then
  /// starts the clock.
  void start();
  void stop();

  double seconds() const { return seconds_; }
  double baselineMb() const { return baseline_kb_ / 1024.0; }
  double peakMb() const { return peak_kb_ / 1024.0; }
  /// False when the kernel refused to reset the peak: peakMb() is then the child's lifetime peak.
  bool peakReset() const { return peak_reset_; }

  std::string info;  // free text for the report (vertex counts and the like), optional

 private:
  std::chrono::steady_clock::time_point t0_;
  double seconds_ = 0.0;
  double baseline_kb_ = 0.0, peak_kb_ = 0.0;
  bool peak_reset_ = false;
};

/// The outcome of one isolated run.
struct Outcome {
  enum class Status { Ok, Error, Crash, Timeout };
  Status status = Status::Ok;
  double seconds = 0.0;
  double baseline_mb = 0.0;  // resident before the algorithm (the process and its input)
  double peak_mb = 0.0;      // peak resident while the algorithm ran, baseline included
  bool peak_reset = false;
  std::string message;  // Error: the body's message; Crash: the signal or exit status
  std::string info;

  double extraMb() const { return peak_mb - baseline_mb; }
};

const char* statusName(Outcome::Status s);

/// Runs `body` in a forked child and waits at most `timeout_s` seconds for it (then kills it). The body
/// returns "" on success or an error message; a body that never calls start()/stop() reports 0 s.
Outcome runIsolated(const std::function<std::string(Probe&)>& body, double timeout_s);

}  // namespace matmesh::bench
