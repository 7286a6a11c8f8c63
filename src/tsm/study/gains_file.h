#pragma once
// What the gains file of a successful tuning holds (`tsm-tune SPEC.json`),
// as a struct; report/tuning_report.h writes it as JSON. It holds no timings,
// so the same inputs give the same file whatever the thread count.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tsm/design/analysis.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/study/falsifier.h"
#include "tsm/study/rate_sweep.h"

namespace tsm {

/// One scenario of the final verification, at the step it ran at.
struct VerifiedScenario {
  ScenarioOutcome outcome;
  double step = 0.0;  ///< [s]
};

/// The answer of a sample-rate sweep (study/rate_sweep.h).
struct SampleRateAnswer {
  std::optional<double> min_hz;  ///< the lowest rate meeting every spec; empty: none
  std::string reason;
};
SampleRateAnswer AnswerOf(const RateSweep& sweep);

/// The spec's own controller, evaluated like the tuned gains.
struct GainsBaseline {
  Gains gains;
  double objective = 0.0;
  bool feasible = false;
  std::optional<SampleRateAnswer> min_sample_rate;
};

struct GainsFile {
  std::string spec;  ///< the spec's name
  std::string law;
  Gains gains;
  Vec eta1, eta2, eta3;  ///< the spec's margins, eqs. (29), (30), (40)
  /// Eqs. (33)–(42) for the tuned gains, when the paper's bounds cover the law.
  std::optional<Analysis> bounds;
  std::vector<VerifiedScenario> verification;  ///< at the spec's step, then at half of it
  /// Per constraint, the fraction of its limit left at the spec's step.
  std::vector<std::pair<std::string, double>> margins_left;
  std::string objective_name;
  double objective = 0.0;  ///< at the spec's step
  std::vector<StageReport> stages;
  int evaluations = 0;
  std::vector<std::string> ceres_changes;
  SearchBox search_box;
  std::vector<std::string> box_shrunk;
  std::uint64_t seed = 0;
  nlohmann::json tuning;  ///< the resolved tuning section
  std::string version;
  std::optional<GainsBaseline> baseline;
  /// The rate sweep of the tuned gains, when it was run.
  std::optional<SampleRateAnswer> min_sample_rate;
  /// With a sampled tuning.deployment: the certified bound there
  /// (design/arm_certificate.h), against the specs q_error, qdot_error.
  std::optional<ArmCertificate> certificate;
  double certificate_rate_hz = 0.0;
  Vec q_error, qdot_error;
  std::vector<FalsifyRound> falsify_rounds;  ///< tuning.falsify, in order
};

/// The sample-rate answers of the tuned gains and the spec's own, when swept.
struct GainsRates {
  std::optional<RateSweep> tuned, baseline;
};

/// The gains file of a successful tuning (status kOk). `baseline` is the
/// spec's own controller evaluated the same way, when it has one.
GainsFile MakeGainsFile(const ProblemSpec& spec, const TuningSetup& setup,
                        const TuningResult& result, const std::optional<Evaluation>& baseline,
                        const GainsRates& rates = {},
                        const std::vector<FalsifyRound>& falsify_rounds = {});

}  // namespace tsm
