#pragma once
// `tsm-tune rates` of a problem spec: the sample-rate sweep of its
// controller (study/rate_sweep.h) on its tuning scenarios, at its deployment
// when tuning.deployment gives one, with what the report says beside it.
// The flow the CLI and the Python module share.
#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/run_control.h"
#include "tsm/design/analysis.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/rate_sweep.h"

namespace tsm {

/// What a rate report says about the sweep besides its points.
struct RateReportContext {
  std::string spec;   ///< the spec's name
  std::string gains;  ///< where the gains came from ("spec" or a gains file)
  Gains gains_values;
  Vec q_error, qdot_error;         ///< the specs [rad], [rad/s]
  std::optional<Analysis> bounds;  ///< eqs. (33), (41), (42), when they cover the law
  nlohmann::json sampled;          ///< the sampled implementation swept (resolved)
  double tolerance = 0.02;
};

struct SpecRatesOptions : RunControl {  ///< progress: (rates done, to run)
  std::vector<double> rates_hz;         ///< empty: RateSweepOptions' default list
  bool certify = true;                  ///< the certified bound at each rate
  int threads = 0;                      ///< for the scenarios of a rate (0: all cores)
};

/// The sweep of one spec, ready to run (the context is known before it runs,
/// so a caller can check its outputs first).
class SpecRates {
 public:
  /// `gains_source` names where the controller's gains came from ("spec" or
  /// a gains file). Throws SpecError when the controller lacks a parameter
  /// of its law or the spec's tuning section is bad.
  SpecRates(const ProblemSpec& spec, const std::string& gains_source,
            const SpecRatesOptions& options);
  const RateReportContext& context() const { return context_; }
  /// Runs the sweep (interrupted when options.stop became true).
  RateSweep Run() const;

 private:
  ProblemSpec spec_;
  SpecRatesOptions options_;
  RateReportContext context_;
};

}  // namespace tsm
