#pragma once
// A Monte-Carlo robustness study of a problem spec (`tsm-tune robust`): the
// variants (controllers × laws × implementations) every sample runs on, and
// the study's configuration as JSON — everything that determines its
// results, so that a checkpoint can be resumed, shards merged and the report
// rebuilt from it alone.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/robust/sample_run.h"
#include "tsm/sim/accuracy_specs.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/robustness_spec.h"

namespace tsm {

/// A controller of the study: the spec with that controller's gains.
struct ControllerChoice {
  std::string label;  ///< "spec" or a gains file's name
  ProblemSpec spec;
};

struct RobustStudy {
  RobustnessSetup setup;
  Vec declared_bound;  ///< per joint, at the spec's disturbance level
  std::vector<Variant> variants;
  /// {"format", "version", "spec", "problem" (the resolved spec), "dof",
  ///  "horizon", "final_window", "robustness", "specs",
  ///  "disturbance", "variants": [{"label", "controller", "law",
  ///  "implementation", "gains", "analytic"}]}
  nlohmann::json config;
};

/// The study of `controllers` (the first is the spec's own or its --gains;
/// setup.laws run on the first's gains). Throws SpecError on bad input.
RobustStudy MakeRobustStudy(const std::vector<ControllerChoice>& controllers,
                            const RobustnessSetup& setup);

/// The accuracy specs of a study's configuration.
AccuracySpecs StudySpecs(const nlohmann::json& config);

}  // namespace tsm
