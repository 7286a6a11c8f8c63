#pragma once
// The certified ultimate bound of a spec's sampled implementation
// (design/arm_certificate.h, docs/sampled_certificate.md), with the
// assumptions it rests on stated for the user.
#include <optional>
#include <string>
#include <vector>

#include "tsm/design/analysis.h"
#include "tsm/design/arm_certificate.h"
#include "tsm/design/arm_entry.h"
#include "tsm/sim/simulation_options.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {

struct SpecCertificate : ArmCertificate {
  double sample_rate_hz = 0.0;
  /// What the bound rests on, one sentence each.
  std::vector<std::string> assumptions;
  /// The runs from the spec's initial state: when they are in an invariant
  /// set, and its bounds (computed only when asked for).
  std::optional<ArmEntry> entry;
};

/// The certificate of `spec` (with the joints' d̄ and continuous-time bounds
/// of `analysis`, twice which is the first domain tried) implemented as
/// `sampled` says; with `entry`, also the entry of the runs from the spec's
/// initial state (design/arm_entry.h, within the horizon).
SpecCertificate CertifySampled(const ProblemSpec& spec, const Analysis& analysis,
                               const SimulationOptions& sampled,
                               const CertificateOptions& options = {}, bool entry = false);

}  // namespace tsm
