#pragma once
// One closed-loop run of a spec (study/spec_simulation.h) as `simulate`
// prints it: JSON and a table.
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/study/spec_simulation.h"

namespace tsm {

/// `simulate --json` (the contract of README).
nlohmann::json ToJson(const ProblemSpec& spec, const SpecSimulation& sim);
/// Human-readable table.
std::string FormatSimulationTable(const ProblemSpec& spec, const SpecSimulation& sim);

}  // namespace tsm
