#pragma once
// Option values the commands parse themselves (beyond CLI11's checks); here
// for the option fuzz harness (tests/fuzz/). `pick --max` limits are
// study/pareto_pick.h's ParseLimits().
#include <string>

#include "tsm/spec/problem_spec.h"

namespace tsm::cli {

/// `--tuning KEY=VALUE`: sets the field KEY of the spec's tuning section to
/// VALUE (JSON, or a string when it does not parse as JSON). Throws
/// InvalidArgument for another KEY or no "=".
void OverrideTuning(ProblemSpec& spec, const std::string& assignment);

}  // namespace tsm::cli
