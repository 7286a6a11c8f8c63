#include "tsm/tune/tuning_status.h"

namespace tsm {

std::string ToString(TuningStatus status) {
  switch (status) {
    case TuningStatus::kOk:
      return "ok";
    case TuningStatus::kAnalyticallyInfeasible:
      return "analytically_infeasible";
    case TuningStatus::kNoFeasibleCandidate:
      return "no_feasible_candidate";
    case TuningStatus::kVerificationFailed:
      return "verification_failed";
    case TuningStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

}  // namespace tsm
