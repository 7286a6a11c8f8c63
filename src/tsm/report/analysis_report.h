#pragma once
// The analytic design of a problem spec (design/analysis.h) as `analyze`
// prints it: JSON and a table.
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/design/analysis.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/spec_analysis.h"

namespace tsm {

/// The "joints" array of `analyze --json` (the contract of README).
nlohmann::json ToJson(const Analysis& analysis);
/// Where d̄ comes from: declared (acceleration level), or eq. (28)
/// maximised over the tube around q_d (torque level) — `analyze --json`'s
/// "d_bar_region".
nlohmann::json DisturbanceRegionJson(const ProblemSpec& spec);
/// Human-readable table.
std::string FormatAnalysisTable(const ProblemSpec& spec, const Analysis& analysis);

/// `analyze --json` (the contract of README): the joints, the sampled-data
/// estimate when there is one, d̄'s region, the model error on the reference
/// and the resolved spec.
nlohmann::json ToJson(const ProblemSpec& spec, const SpecAnalysis& a);
/// `analyze`'s table, then the sampled-data estimate per joint.
std::string FormatSpecAnalysis(const ProblemSpec& spec, const SpecAnalysis& a);

}  // namespace tsm
