// Forked, memory-isolated measurements (isolate.hpp). Linux only: /proc/self/status gives VmRSS and
// VmHWM, and writing "5" to /proc/self/clear_refs (Linux >= 4.0) resets VmHWM to the current RSS, so the
// peak excludes the input generation that ran before the algorithm.
#include "isolate.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>

namespace matmesh::bench {
namespace {

// kB from a "Key:   123 kB" line of /proc/self/status; 0 when missing.
double statusKb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const size_t len = std::strlen(key);
  while (std::getline(in, line)) {
    if (line.compare(0, len, key) == 0 && line.size() > len && line[len] == ':') {
      return std::strtod(line.c_str() + len + 1, nullptr);
    }
  }
  return 0.0;
}

// What the child sends back: plain bytes through a pipe.
struct Message {
  int ok = 0;
  int peak_reset = 0;
  double seconds = 0.0, baseline_kb = 0.0, peak_kb = 0.0;
  char text[2048] = {};
  char info[512] = {};
};

void copyText(char* dst, size_t size, const std::string& s) {
  const size_t n = std::min(size - 1, s.size());
  std::memcpy(dst, s.data(), n);
  dst[n] = '\0';
}

bool writeAll(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t w = write(fd, p, size);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    size -= static_cast<size_t>(w);
  }
  return true;
}

}  // namespace

void Probe::start() {
  baseline_kb_ = statusKb("VmRSS");
  {
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";
    clear.flush();
    peak_reset_ = static_cast<bool>(clear);
  }
  t0_ = std::chrono::steady_clock::now();
}

void Probe::stop() {
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  peak_kb_ = statusKb("VmHWM");
}

const char* statusName(Outcome::Status s) {
  switch (s) {
    case Outcome::Status::Ok:
      return "ok";
    case Outcome::Status::Error:
      return "error";
    case Outcome::Status::Crash:
      return "crash";
    case Outcome::Status::Timeout:
      return "timeout";
  }
  return "?";
}

Outcome runIsolated(const std::function<std::string(Probe&)>& body, double timeout_s) {
  Outcome out;
  int fds[2];
  if (pipe(fds) != 0) {
    out.status = Outcome::Status::Crash;
    out.message = std::string("pipe: ") + std::strerror(errno);
    return out;
  }
  // Buffered output would otherwise be written twice, once by each process.
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) {
    out.status = Outcome::Status::Crash;
    out.message = std::string("fork: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return out;
  }
  if (pid == 0) {
    close(fds[0]);
    Message m;
    Probe probe;
    std::string error;
    try {
      error = body(probe);
    } catch (const std::exception& e) {
      error = std::string("exception: ") + e.what();
    } catch (...) {
      error = "unknown exception";
    }
    m.ok = error.empty() ? 1 : 0;
    m.peak_reset = probe.peakReset() ? 1 : 0;
    m.seconds = probe.seconds();
    m.baseline_kb = probe.baselineMb() * 1024.0;
    m.peak_kb = probe.peakMb() * 1024.0;
    copyText(m.text, sizeof m.text, error);
    copyText(m.info, sizeof m.info, probe.info);
    const bool sent = writeAll(fds[1], &m, sizeof m);
    close(fds[1]);
    _exit(sent ? 0 : 3);
  }

  close(fds[1]);
  Message m;
  size_t got = 0;
  bool timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char* dst = reinterpret_cast<char*>(&m);
  while (got < sizeof m) {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min(left * 1000.0, 1e9)) + 1);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // re-checks the deadline
    const ssize_t r = read(fds[0], dst + got, sizeof m - got);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;  // the child died before sending everything
    got += static_cast<size_t>(r);
  }
  close(fds[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  if (timed_out) {
    out.status = Outcome::Status::Timeout;
    out.message = "no result after " + std::to_string(static_cast<int>(timeout_s)) + " s";
    return out;
  }
  if (got < sizeof m) {
    out.status = Outcome::Status::Crash;
    if (WIFSIGNALED(status)) {
      out.message = std::string("killed by signal ") + strsignal(WTERMSIG(status));
    } else {
      out.message = "exited with status " + std::to_string(WEXITSTATUS(status)) + " without a result";
    }
    return out;
  }
  out.status = m.ok ? Outcome::Status::Ok : Outcome::Status::Error;
  out.seconds = m.seconds;
  out.baseline_mb = m.baseline_kb / 1024.0;
  out.peak_mb = m.peak_kb / 1024.0;
  out.peak_reset = m.peak_reset != 0;
  out.message = m.text;
  out.info = m.info;
  return out;
}

}  // namespace matmesh::bench
