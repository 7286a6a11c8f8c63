#pragma once
// What a multi-objective tuning writes (`tsm-tune SPEC.json --pareto`), as a
// struct; report/pareto_report.h writes it as front.json and front.html.
// Like the gains file it holds no timings.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tsm/design/analysis.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/tune/pareto_front.h"
#include "tsm/tune/pareto_tuner.h"

namespace tsm {

struct ParetoBaseline {
  Gains gains;
  Objectives objectives;   ///< at the spec's step
  bool feasible = false;   ///< meets every constraint there
  bool dominated = false;  ///< some point of the front dominates it
};

struct ParetoFile {
  std::string spec, law;
  std::vector<Metric> objectives;
  std::vector<std::string> definitions;  ///< per objective, what its value is (Definition())
  std::vector<FrontPoint> points;
  std::vector<std::optional<Analysis>> bounds;  ///< per point, eqs. (33)–(42)
  size_t knee = 0;
  Objectives reference;
  double hypervolume = 0.0;
  std::optional<ParetoBaseline> baseline;
  int evaluations = 0, generations = 0, found = 0, failed_verification = 0,
      dominated_after_verification = 0;
  std::uint64_t seed = 0;
  nlohmann::json tuning;  ///< the resolved tuning section
  std::string version;
};

/// The file of a tuning with status kOk. `baseline` is the spec's own
/// controller evaluated at the spec's step, when it has one.
ParetoFile MakeParetoFile(const ProblemSpec& spec, const TuningSetup& setup,
                          const ParetoTuningResult& result,
                          const std::optional<Evaluation>& baseline);

}  // namespace tsm
