#pragma once
// Long-running commands' terminal feedback: a progress bar with rate and ETA
// on stderr (only when stderr is a terminal), and Ctrl-C / SIGTERM turned
// into a stop flag the work polls, so it can stop cleanly.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

namespace tsm::cli {

class Progress {
 public:
  /// `unit` names what is counted ("samples", "candidates").
  explicit Progress(std::string unit);
  void operator()(std::uint64_t done, std::uint64_t total);
  /// This bar as the (done, total) callback of the tuner, the Pareto search
  /// and the rate sweep; it must outlive the callback.
  std::function<void(int, int)> Callback();

 private:
  using Clock = std::chrono::steady_clock;
  std::string unit_;
  bool tty_;
  Clock::time_point start_, last_;
};

/// While alive, SIGINT and SIGTERM set the flag instead of killing the process.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  const std::atomic<bool>& flag() const;
};

}  // namespace tsm::cli
