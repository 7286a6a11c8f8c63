#pragma once
// The summary of a robustness study, built from its configuration and its
// records alone (so a resumed run, merged shards and one run agree).
// report/robust_summary_report.h writes it as summary.json and as text.
//
// Per variant: success rate against the specs (AccuracySpecs::JointMeets on
// a completed run) per joint and overall with a 95 % Wilson interval;
// percentiles (p5, p50, p95, p99, max; a settle time not held or a run that
// did not complete counts as +∞) of settle times, peak torque, chattering
// index, final |q̃|, |q̃̇|, |s| and the realized lumped disturbance; the
// analytic check; the check of the certified bound of a sampled law; the
// worst samples.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tsm/io/robust_checkpoint.h"
#include "tsm/study/study_config.h"

namespace tsm {

/// Relative slack when comparing a simulated value with an analytic bound.
inline constexpr double kBoundTolerance = 1e-9;

/// Percentiles of a set of values (+∞ allowed; type 7 quantiles).
struct Percentiles {
  bool empty = true;  ///< no values: every field is meaningless
  double p5 = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;
};

/// A success count with its 95 % Wilson interval.
struct SuccessRate {
  std::int64_t successes = 0, samples = 0;
  double rate = 0.0, low = 0.0, high = 1.0;
};

/// One metric's percentiles, per joint.
struct MetricPercentiles {
  std::string metric;  ///< "settle_time_q", ... (the JointMetrics field names)
  std::string unit;    ///< "s", "N m", ... (s of eq. 13 is in rad, as q̃)
  std::vector<Percentiles> joints;
};

/// A (sample, joint) whose final window exceeds Δ or the eq. (42) bound.
struct BoundViolation {
  std::uint64_t index = 0;
  int joint = 0;  ///< 0-based
  double final_abs_s = 0.0, delta = 0.0;
  double final_abs_q_error = 0.0, q_error_bound = 0.0;
  double max_lumped_disturbance = 0.0;
};

/// How much of the guarantee a joint uses: final |s|/Δ and final |q̃|/bound.
struct BoundTightness {
  Percentiles s_over_delta, q_error_over_bound;
};

/// The guarantee of eqs. (33), (42) checked on every completed sample whose
/// realized lumped disturbance stayed within d̄ (the |q̃| bound only on joints
/// whose settling estimate ends before the final window starts).
struct AnalyticCheck {
  std::vector<double> d_bar, settling_estimate;
  double final_window_start = 0.0;
  std::vector<bool> q_bound_checked;  ///< per joint
  std::int64_t within_bound = 0;      ///< samples within d̄ on every joint
  std::int64_t violation_count = 0;   ///< of them, samples with a violation
  std::vector<BoundViolation> violations;
  std::vector<BoundTightness> tightness;  ///< per joint
};

/// A (sample, joint) whose final window exceeds the certified bound of the sampled law.
struct CertifiedViolation {
  std::uint64_t index = 0;
  int joint = 0;  ///< 0-based
  double final_abs_q_error = 0.0, q_error_bound = 0.0;
  double final_abs_qdot_error = 0.0, qdot_error_bound = 0.0;
};

/// The certified ultimate bound of the sampled law (study/spec_certificate.h) checked, like the
/// analytic one, on every completed sample whose realized lumped disturbance stayed within d̄
/// (on the joints whose settling estimate ends before the final window starts; on every joint
/// of a law without the estimate).
struct CertifiedCheck {
  double sample_rate_hz = 0.0;
  bool certified = false;
  std::string reason;  ///< why there is no certificate (then nothing is checked)
  std::vector<double> d_bar, q_error_bound, qdot_error_bound;
  std::vector<bool> bound_checked;   ///< per joint
  std::int64_t within_bound = 0;     ///< samples within d̄ on every joint
  std::int64_t violation_count = 0;  ///< of them, samples with a violation
  std::vector<CertifiedViolation> violations;
  /// Per joint, final |q̃|/bound and |q̃̇|/bound over the samples checked.
  std::vector<Percentiles> q_error_over_bound, qdot_error_over_bound;
};

struct WorstSample {
  std::uint64_t index = 0;
  double spec_ratio = 0.0;  ///< max over joints of final |q̃|/spec, |q̃̇|/spec; +∞ if incomplete
  std::string status;
  nlohmann::json sample;  ///< the drawn parameters, as the checkpoint holds them
};

struct VariantSummary {
  std::string label, controller, law, implementation;
  std::map<std::string, std::int64_t> statuses;  ///< samples per simulation status
  SuccessRate success;
  std::vector<SuccessRate> joint_success;
  std::vector<MetricPercentiles> percentiles;
  std::optional<AnalyticCheck> analytic_check;    ///< law (45) only
  std::optional<CertifiedCheck> certified_check;  ///< sampled implementations only
  std::vector<WorstSample> worst;                 ///< largest spec ratio first
};

struct RobustSummary {
  StudyConfig config;
  std::uint64_t samples = 0;  ///< records summarized
  Shard shard;
  std::vector<VariantSummary> variants;  ///< empty when there are no records
};

/// The summary of `records` (sorted by index) of a study.
RobustSummary SummarizeStudy(const StudyConfig& config, const std::vector<SampleRecord>& records,
                             const Shard& shard);
/// The summary of a checkpoint's records under its header's configuration.
RobustSummary SummarizeCheckpoint(const CheckpointContent& content, const Shard& shard);

}  // namespace tsm
