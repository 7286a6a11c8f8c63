#pragma once
// What one box of the entry's tube remembers of its own run
// (docs/sampled_certificate.md, "The entry time"): the commands its law
// computed that a delay still holds back, and the error of the q̇ estimate
// its law is given. Carried per box while the tube follows the transient,
// they keep the law's output on each box that box's own, where a bound over
// the whole tube (an input d samples old, an estimate that lags by up to
// lag · sup|q̈|) widens every box by the fastest part of the transient.
#include <vector>

#include "tsm/design/interval.h"
#include "tsm/design/sampled_certificate.h"

namespace tsm {

/// One joint's rules for what a box remembers.
struct TubeMemoryRule {
  int delay = 0;           ///< D: the samples a command waits, rounded up
  bool switches = false;   ///< a fractional delay: the command applied switches inside the sample
  bool estimated = false;  ///< q̇ from differences of q (else measured, within edot_error)
  /// The filter's gain α (1: a backward difference): the estimate keeps 1 − α of its error.
  double alpha = 1.0;
  double e_error = 0.0, edot_error = 0.0;  ///< the fixed input errors [rad, rad/s]
  double period = 0.0;                     ///< T [s]

  static TubeMemoryRule Of(const SampledMeasurement& m, double period);
  /// Whether a box has anything to remember (a delay or an estimated q̇).
  bool needed() const { return delay > 0 || estimated; }
};

struct BoxMemory {
  /// Commands computed and not yet applied, oldest first: at sample k those of
  /// samples max(0, k − D) to k − 1 [rad/s²].
  std::vector<Enclosure> queued;
  /// The q̇ estimate's error at this sample: what the law's q̃̇ input is off by [rad/s].
  Enclosure estimate_error{0.0};

  /// At the first sample: nothing queued; the estimate starts from the measured q̇.
  static BoxMemory Start(const TubeMemoryRule& rule);
  /// The hull of both (a cell of a re-gridded tube that several boxes touch).
  void HullWith(const BoxMemory& other);
};

/// The law's input for a state in `x` with `memory`.
Box2 InputOf(const TubeMemoryRule& rule, const Box2& x, const BoxMemory& memory);

/// The error's acceleration the law applies over sample k when it computed
/// `computed` now: the command D samples old (or, with a fractional delay,
/// either it or the next), `unactuated` before the first command arrives.
Enclosure Applied(const TubeMemoryRule& rule, const BoxMemory& memory, const Enclosure& computed,
                  const Enclosure& unactuated, int k);

/// The memory at sample k + 1: `computed` queued, the command applied taken
/// off, and the estimate's error moved by the sample,
///   ε' = (1 − α) ε − (1 − α/2) T (q̈_d + applied + [−w̄, w̄]) + α [−2 e_error/T, 2 e_error/T],
/// with `qddot_ref` the range of q̈_d over the sample.
BoxMemory NextMemory(const TubeMemoryRule& rule, const BoxMemory& memory, const Enclosure& computed,
                     const Enclosure& applied, const Enclosure& qddot_ref, double w_bar, int k);

}  // namespace tsm
