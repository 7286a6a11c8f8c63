#pragma once
// The certified bound of the sampled law (study/spec_certificate.h) as a
// table, as text lines and as JSON (the `certified` key of analyze --json).
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/spec/problem_spec.h"
#include "tsm/study/spec_certificate.h"

namespace tsm {

/// A table per joint: the bounds on |q~|, |q~dot|, |s|, the map's inputs and
/// whether the specs are met; then the assumptions.
std::string FormatCertificate(const ProblemSpec& spec, const SpecCertificate& c);

/// {sample_rate_hz, certified, reason, joints: [{q_error, qdot_error, s,
/// w_bar, d_bar, drift, clipped, reference_term, command, meets_q_error,
/// meets_qdot_error}], assumptions}; the joints' bounds are null when not
/// certified.
nlohmann::json ToJson(const ProblemSpec& spec, const SpecCertificate& c);

}  // namespace tsm
