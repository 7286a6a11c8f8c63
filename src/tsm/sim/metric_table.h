#pragma once
// The one table of metrics: every per-joint quantity a run measures
// (sim/metrics.h), the derived settle time, and the candidate-level values a
// Pareto search can trade (the certified |q~| bound, the lowest sample rate).
// The tuner, the Pareto search, the JSON writers and readers, the summaries,
// the figures and the Python module read names, units, values and where a
// metric is shown from here: adding a metric is one row (docs/development.md).
//
// Every metric is "lower is better", so its worst over joints and scenarios
// is the maximum (WorstOf()).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tsm/sim/metrics.h"

namespace tsm {

enum class Metric {
  kSettleTimeQ,
  kSettleTimeQdot,
  kReachTimeS,
  kPeakTorque,
  kRmsTorque,
  kSettleTime,  ///< max(settle_time_q, settle_time_qdot)
  kChatteringIndex,
  kFinalAbsQError,
  kFinalAbsQdotError,
  kFinalAbsS,
  kMaxAbsQError,
  kMaxAbsQdotError,
  kTorqueTotalVariation,
  kTauHfRms,
  kSaturationFraction,
  kMaxLumpedDisturbance,  ///< max |d| along a robustness sample's run
  kQErrorBound,           ///< the guaranteed |q~| of a candidate (tune/pareto_tuner.h)
  kMinSampleRate,         ///< the lowest sample rate meeting every spec (study/rate_sweep.h)
};

/// Where a metric's value comes from.
enum class MetricSource {
  kJoint,      ///< a JointMetrics number
  kJointTime,  ///< a JointMetrics settle time: empty when the band is not held
  kDerived,    ///< computed from other per-joint metrics (a time: empty when unheld)
  kRobustRun,  ///< per joint of a robustness sample's run (robust/sample_run.h)
  kCandidate,  ///< one value per candidate, not per joint (not in JointMetrics)
};

/// Where a metric is shown, besides `simulate --json` and checkpoints (every
/// stored metric): a bit mask.
enum MetricShown : unsigned {
  kShownNowhereElse = 0,
  kInTuningRecord = 1u << 0,   ///< the gains file's per-scenario outcomes
  kInRobustSummary = 1u << 1,  ///< robustness studies' percentiles
  kInConvergence = 1u << 2,    ///< the step-halving convergence check
  kInRateWorst = 1u << 3,      ///< rates.json's worst over scenarios per rate
  kInEcdf = 1u << 4,           ///< robust reports' distribution figures
};

struct MetricInfo {
  Metric id;
  std::string_view name;       ///< JSON key and the name users write
  std::string_view objective;  ///< its name as an objective; empty: not one
  std::string_view label;      ///< for tables and figures
  std::string_view unit;       ///< "N·m", "s", ...; empty: dimensionless
  MetricSource source;
  /// MetricsAccumulator::AtLeast() bounds it from below during a run, so a
  /// run cut off or ended early still gives a valid lower bound.
  bool bounded_during_run;
  bool log_scale;  ///< figures plot it on a log axis
  unsigned shown;  ///< MetricShown bits
  std::string_view definition;
};

/// Every metric, in the order of Metric.
inline constexpr size_t kMetricCount = static_cast<size_t>(Metric::kMinSampleRate) + 1;
const std::array<MetricInfo, kMetricCount>& MetricTable();
const MetricInfo& Info(Metric m);
/// The metric named `name` (its JSON key), or empty.
std::optional<Metric> MetricNamed(std::string_view name);
/// Its name as an objective ("chattering" for kChatteringIndex).
std::string ObjectiveName(Metric m);
/// The metric whose objective name is `name`, or empty.
std::optional<Metric> ObjectiveNamed(std::string_view name);
/// Objective names in table order; `simulated_only`: those a weighted sum
/// can hold (measured per joint in simulation).
std::vector<std::string> ObjectiveNames(bool simulated_only);
/// The metrics with every bit of `shown`, in table order.
std::vector<Metric> MetricsShown(unsigned shown);
/// Stored in JointMetrics (sources kJoint and kJointTime).
bool IsStored(const MetricInfo& m);
/// A time, empty when its band is not held.
bool IsTime(const MetricInfo& m);
/// The unit with ASCII spaces for "·" (terminal text and the reports that
/// use it).
std::string PlainUnit(std::string_view unit);

/// The value of per-joint metric `m` of `joint`; a time not held is empty.
std::optional<double> ValueOf(Metric m, const JointMetrics& joint);
/// The value, a time not held counting as `unheld`.
double ValueOr(Metric m, const JointMetrics& joint, double unheld);
/// Sets stored metric `m` of `joint` (a time: empty sets it unheld).
void SetValue(Metric m, JointMetrics& joint, std::optional<double> value);
/// The worst (largest) ValueOr() over `joints`, 0 for none.
double WorstOf(Metric m, const std::vector<JointMetrics>& joints, double unheld);

}  // namespace tsm
