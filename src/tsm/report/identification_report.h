#pragma once
// The files of `tsm-tune identify -o DIR` (README, "Identification"):
// identification.json (every parameter with its standard deviation and the
// URDF's value, the base parameters, the condition number, the friction, the
// residual statistics), disturbance.json (a nominal model and disturbance
// bound to paste into a problem spec) and identified.urdf.
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/study/identification_study.h"

namespace tsm {

nlohmann::json IdentificationJson(const IdentificationSpec& spec, const IdentificationStudy& study);

/// The problem-spec fragment: "nominal" (the identified model, file
/// `urdf_name` in DIR) and "disturbance" (a torque-level bound from the
/// validation residual, or the identification residual without validation logs, by
/// spec.bound: a statistic of |r| per joint times a margin).
nlohmann::json DisturbanceFragment(const IdentificationSpec& spec, const IdentificationStudy& study,
                                   const std::string& urdf_name);

/// A summary for the terminal: rank, condition number, residuals per joint.
std::string FormatIdentificationSummary(const IdentificationStudy& study);

/// Writes the three files into `dir` (created), each atomically.
void WriteIdentificationReport(const std::string& dir, const IdentificationSpec& spec,
                               const IdentificationStudy& study);

}  // namespace tsm
