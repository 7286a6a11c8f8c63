#pragma once
// What the tool made of a spec's URDF models: the bodies (and which links
// were lumped into each), the locked side joints, the joints taken as
// unlimited, where each joint inertia came from, the links fixed to the
// base. analyze and simulate show it, as text and under "models" in JSON.
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/spec/problem_spec.h"

namespace tsm {

/// {"plant": {...}, "nominal": {...}} for the URDF models of the spec (a
/// nominal model that is the plant is not repeated); null when neither is
/// a URDF model.
nlohmann::json ModelReportJson(const ProblemSpec& spec);

/// The same as lines of text (empty when there is nothing to say beyond
/// the bodies of a plain chain).
std::string ModelReportText(const ProblemSpec& spec);

}  // namespace tsm
