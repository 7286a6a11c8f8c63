#pragma once
// Option values the commands parse themselves (beyond CLI11's checks); here
// for the option fuzz harness (tests/fuzz/).
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "tsm/spec/problem_spec.h"

namespace tsm::cli {

/// `--tuning KEY=VALUE`: sets the field KEY of the spec's tuning section to
/// VALUE (JSON, or a string when it does not parse as JSON). Throws
/// InvalidArgument for another KEY or no "=".
void OverrideTuning(ProblemSpec& spec, const std::string& assignment);

/// `pick --max NAME=VALUE`: the limits on a front's objectives, `names`.
/// Throws InvalidArgument for another NAME or a VALUE that is no number.
std::vector<std::pair<std::string, double>> ParseLimits(const std::vector<std::string>& args,
                                                        const nlohmann::json& names);

}  // namespace tsm::cli
