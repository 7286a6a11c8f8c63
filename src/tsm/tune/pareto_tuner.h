#pragma once
// Multi-objective tuning: the tuning
// problem's constraints as they are, 2 to 4 objectives each maximised over
// scenarios and joints, searched by NSGA-II (tune/pareto_search.h) after the
// analytic feasibility check; every point of the final front is verified as
// the single answer is (the spec's step and half of it), and the verified
// points that stay non-dominated are the front.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tsm/tune/feasibility.h"
#include "tsm/tune/pareto_search.h"
#include "tsm/tune/tuner.h"
#include "tsm/tune/tuning_status.h"

namespace tsm {

enum class ObjectiveMetric {
  kPeakTorque,   ///< max |τ| [N·m]
  kRmsTorque,    ///< RMS τ [N·m]
  kSettleTime,   ///< max(settle_q, settle_qdot), the horizon when unheld [s]
  kChattering,   ///< chattering index [N·m/s]
  kQErrorBound,  ///< the guaranteed |q̃| of eq. (42) [rad] (laws the paper's bounds cover)
  /// The lowest sample rate meeting every spec [Hz] (study/rate_sweep.h),
  /// kNoSampleRateHz when none up to 10 kHz does.
  kMinSampleRate,
};

/// The min_sample_rate of a design that no rate meets the specs at [Hz].
inline constexpr double kNoSampleRateHz = 1e7;

/// Computes the min_sample_rate objective of `gains` on `problem` (whose
/// scenarios it runs on the caller's thread); supplied by the caller, since
/// the rate search is a study (study/rate_sweep.h).
using RateObjective = std::function<double(const TuningProblem&, const Gains&)>;

/// "peak_torque", "rms_torque", "settle_time", "chattering", "q_error_bound".
std::string ToString(ObjectiveMetric m);
std::optional<ObjectiveMetric> ParseObjectiveMetric(const std::string& name);
std::vector<std::string> ObjectiveMetricNames();
/// The unit of a metric's values ("N·m", "s", ...).
std::string Unit(ObjectiveMetric m);

struct ParetoTuningOptions {
  std::vector<ObjectiveMetric> objectives;
  int population = 64;
  int generations = 50;
  /// Required when `objectives` holds kMinSampleRate.
  RateObjective min_sample_rate;
};

/// The objectives of one evaluation `e` of `gains` on `problem`, each the
/// worst over scenarios and joints.
std::vector<double> ObjectiveValuesOf(const TuningProblem& problem, const Gains& gains,
                                      const Evaluation& e, const ParetoTuningOptions& pareto,
                                      double horizon);

/// A verified point of the front.
struct FrontPoint {
  Gains gains;
  std::vector<double> objectives;          ///< at the spec's step
  std::vector<Verification> verification;  ///< at the spec's step and half of it
};

struct ParetoTuningResult {
  TuningStatus status = TuningStatus::kNoFeasibleCandidate;
  std::string message;
  FeasibilityReport feasibility;
  std::vector<FrontPoint> front;  ///< verified and non-dominated, sorted by the first objective
  int found = 0;                  ///< points of the search's front
  int failed_verification = 0;    ///< of those, failing a verification step
  int dominated_after_verification = 0;
  int evaluations = 0;  ///< simulated candidates of the search
  int generations = 0;
};

/// `o` gives the box, shared gains, seed, start point (the spec's gains, put
/// in the first population), verification steps, stop flag and progress.
ParetoTuningResult TunePareto(const TuningProblem& problem, const TuningOptions& o,
                              const ParetoTuningOptions& pareto);

}  // namespace tsm
