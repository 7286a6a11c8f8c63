#pragma once
// The step-halving check (study/convergence_check.h) as `simulate
// --check-convergence` prints it: JSON and a line per unconverged metric.
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/study/convergence_check.h"

namespace tsm {

nlohmann::json ToJson(const ConvergenceCheck& check);
std::string FormatConvergence(const ConvergenceCheck& check);

}  // namespace tsm
