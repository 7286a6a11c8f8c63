#pragma once
// How a long computation is watched and stopped: the flag it polls and the
// (done, total) callback it reports to. The options of every such
// computation derive from it; each says when it reads the flag and what it
// counts.
#include <atomic>
#include <functional>

namespace tsm {

struct RunControl {
  /// When it becomes true the computation stops at its next stop point, with
  /// what it has (its result then says it was interrupted).
  const std::atomic<bool>* stop = nullptr;
  /// Called with (done, total) as the work advances.
  std::function<void(int, int)> progress;

  bool Stopped() const { return stop && stop->load(); }
  void Report(int done, int total) const {
    if (progress) progress(done, total);
  }
};

}  // namespace tsm
