#pragma once
// The certified ultimate bound of a spec's sampled implementation
// (design/arm_certificate.h, docs/sampled_certificate.md), with the
// assumptions it rests on stated for the user.
#include <string>
#include <vector>

#include "tsm/design/analysis.h"
#include "tsm/design/arm_certificate.h"
#include "tsm/sim/simulation_options.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {

struct SpecCertificate : ArmCertificate {
  double sample_rate_hz = 0.0;
  /// What the bound rests on, one sentence each.
  std::vector<std::string> assumptions;
};

/// The certificate of `spec` (with the joints' d̄ and continuous-time bounds
/// of `analysis`, twice which is the first domain tried) implemented as
/// `sampled` says.
SpecCertificate CertifySampled(const ProblemSpec& spec, const Analysis& analysis,
                               const SimulationOptions& sampled,
                               const CertificateOptions& options = {});

}  // namespace tsm
