#pragma once
// The certified ultimate bound of a spec's sampled implementation
// (docs/sampled_certificate.md): per joint, the invariant set of the
// one-sample error map (design/sampled_certificate.h) with the inputs of that
// map bounded from the spec: d̄ of eq. (28), the drift of the held torque and
// of q̈_d inside a sample (design/inverse_dynamics_drift.h), the encoder,
// the measurement noise (taken as bounded at kNoiseSigmas standard
// deviations), the q̇ estimate, the delay and the torque limit.
#include <string>
#include <vector>

#include "tsm/design/analysis.h"
#include "tsm/design/sampled_certificate.h"
#include "tsm/sim/simulation_options.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {

/// Gaussian measurement noise is bounded at this many standard deviations.
inline constexpr double kNoiseSigmas = 5.0;

struct SpecCertificate {
  double sample_rate_hz = 0.0;
  /// Empty when every joint is certified; else why not (the first reason).
  std::string reason;
  std::vector<JointCertificate> joints;
  Vec d_bar;           ///< eq. (28) [rad/s²]
  Vec drift;           ///< δ̄ of the held torque [rad/s²]
  Vec clipped;         ///< what the actuator's torque limit clips off, as acceleration [rad/s²]
  Vec reference_term;  ///< (age + T) sup|d q̈_d/dt| [rad/s²]
  Vec w_bar;           ///< d̄ + δ̄ + clipped + reference term: w̄ of the map [rad/s²]
  /// What the bound rests on, one sentence each.
  std::vector<std::string> assumptions;

  bool certified() const { return reason.empty(); }
};

/// The certificate of `spec` (with the joints' d̄ and continuous-time bounds
/// of `analysis`) implemented as `sampled` says.
SpecCertificate CertifySampled(const ProblemSpec& spec, const Analysis& analysis,
                               const SimulationOptions& sampled,
                               const CertificateOptions& options = {});

}  // namespace tsm
