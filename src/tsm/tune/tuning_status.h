#pragma once
// How a tuning run ended: the single-objective tuner and the Pareto search
// alike (a Pareto search has no separate verification failure: a point that
// fails it is left off the front).
#include <string>

namespace tsm {

enum class TuningStatus {
  kOk,                      ///< gains found and verified
  kAnalyticallyInfeasible,  ///< no point of the box meets eqs. (41)/(42)
  kNoFeasibleCandidate,     ///< the search found no candidate meeting every constraint
  kVerificationFailed,      ///< feasible at the search step, not at the verification steps
  kInterrupted,             ///< stopped by the run's stop flag before the search ended
};

/// "ok", "analytically_infeasible", "no_feasible_candidate",
/// "verification_failed", "interrupted".
std::string ToString(TuningStatus status);

}  // namespace tsm
