#pragma once
// A Monte-Carlo robustness study of a problem spec (`tsm-tune robust`): the
// variants (controllers × laws × implementations) every sample runs on, and
// the study's configuration (study/study_config.h).
#include <optional>
#include <string>
#include <vector>

#include "tsm/robust/sample_run.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/study/study_config.h"

namespace tsm {

/// A controller of the study: the spec with that controller's gains.
struct ControllerChoice {
  std::string label;  ///< "spec" or a gains file's name
  ProblemSpec spec;
};

/// "dir/NAME.gains.json" → "NAME": a gains file's label in a study.
std::string GainsLabel(const std::string& path);

/// The study's controllers: the spec's own ("spec") or `gains`, then each of
/// `compare`, labelled by GainsLabel (made unique). Throws SpecError when a
/// gains file does not fit the spec.
std::vector<ControllerChoice> ControllerChoices(const ProblemSpec& spec,
                                                const std::optional<GainsDocument>& gains,
                                                const std::vector<GainsDocument>& compare);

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
