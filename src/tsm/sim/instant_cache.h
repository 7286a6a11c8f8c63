#pragma once
// A cache of a pure function of time for one simulation run (internal to
// the simulator).
#include <array>
#include <limits>

namespace tsm::sim_internal {

// The values of a pure function of time at the last three distinct instants
// asked for. One RK4 step evaluates the right-hand side at t, twice at
// t + h/2 and at t + h, which is usually the next step's t; the continuous
// path observes t after the step, a sampled run at the sample instants. Per
// run, so never shared. A miss has fill(t, entry) write the value into the
// oldest entry in place, with no value returned and copied.
template <typename T>
class InstantCache {
 public:
  template <typename Fill>
  const T& At(double t, Fill&& fill) {
    for (const Entry& e : entries_) {
      if (e.t == t) return e.value;
    }
    Entry& e = entries_[next_];
    if (++next_ == kEntries) next_ = 0;
    e.t = t;
    fill(t, e.value);
    return e.value;
  }

 private:
  struct Entry {
    double t = std::numeric_limits<double>::quiet_NaN();  // equal to no instant
    T value;
  };
  static constexpr int kEntries = 3;
  std::array<Entry, kEntries> entries_;
  int next_ = 0;
};

}  // namespace tsm::sim_internal
