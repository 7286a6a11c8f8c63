#pragma once
// The certified bound of the sampled law (design/arm_certificate.h,
// study/spec_certificate.h) as a table, and as JSON (the `certified` key of
// analyze --json, and of each rate of `rates`).
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/spec/problem_spec.h"
#include "tsm/study/spec_certificate.h"

namespace tsm {

/// A table per joint: the bounds on |q~|, |q~dot|, |s|, the map's inputs and
/// whether the specs are met; then the assumptions.
std::string FormatCertificate(const ProblemSpec& spec, const SpecCertificate& c);

/// {certified, reason, joints: [{q_error, qdot_error, s, w_bar, d_bar,
/// drift, clipped, reference_term, command, meets_q_error,
/// meets_qdot_error}]} against the specs; joints is empty when not certified.
nlohmann::json ToJson(const ArmCertificate& c, const Vec& q_error, const Vec& qdot_error);

/// The same with sample_rate_hz and assumptions.
nlohmann::json ToJson(const ProblemSpec& spec, const SpecCertificate& c);

/// max_i |q~_i| bound / q_error_i, or nullopt when not certified.
std::optional<double> CertifiedQRatio(const ArmCertificate& c, const Vec& q_error);

}  // namespace tsm
