#pragma once
// A Monte-Carlo robustness study of a problem spec (`tsm-tune robust`): the
// variants (controllers × laws × implementations) every sample runs on, and
// the study's configuration (study/study_config.h).
#include <string>
#include <vector>

#include "tsm/robust/sample_run.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/study/study_config.h"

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
  StudyConfig config;
};

/// The study of `controllers` (the first is the spec's own or its --gains;
/// setup.laws run on the first's gains). Throws SpecError on bad input.
RobustStudy MakeRobustStudy(const std::vector<ControllerChoice>& controllers,
                            const RobustnessSetup& setup);

}  // namespace tsm
