#pragma once
// The certified ultimate bound of an arm's sampled law (docs/sampled_certificate.md):
// per joint, the invariant set of the one-sample error map
// (design/sampled_certificate.h), with the map's disturbance w̄ made of d̄
// of eq. (28), the drift of the held torque and of q̈_d inside a sample and
// the torque the actuator clips (design/inverse_dynamics_drift.h). The drift
// and the clipped torque grow with every joint's set, so the sets and w̄ are
// found together: a round's sets hold when the w̄ they used covers what
// they need.
#include <memory>
#include <string>
#include <vector>

#include "tsm/control/reaching_law.h"
#include "tsm/design/robustness_bounds.h"
#include "tsm/design/sampled_certificate.h"
#include "tsm/model/manipulator.h"
#include "tsm/reference/reference.h"

namespace tsm {

struct ArmCertificateInput {
  std::shared_ptr<const Manipulator> nominal;  ///< M0, C0, G0 of eq. (24)
  std::shared_ptr<const Reference> reference;
  double horizon = 0.0;  ///< [s] over which q_d and the dynamics are sampled
  std::shared_ptr<const ReachingLaw> law;
  Vec beta, gamma;   ///< sliding surface, eq. (13)
  Vec d_bar;         ///< eq. (28) per joint [rad/s²]
  Vec torque_limit;  ///< per joint [N·m]; empty: none
  /// Per joint [N·m/s]; empty: none. The certificate holds where the command
  /// never moves faster, so that the limiter stays idle.
  Vec torque_rate_limit;
  Vec region_radius;    ///< |q − q_d| <= r where d̄ holds [rad]; empty: everywhere
  double period = 0.0;  ///< T [s]
  /// Per joint: the law's input errors (qddot_ref is filled in here).
  std::vector<SampledMeasurement> measurement;
  /// Per joint, the half-widths [rad, rad/s] of the first domain tried
  /// (e.g. twice the continuous-time bounds); empty: 1e-3 and 1e-2.
  Vec e_half, edot_half;
};

struct ArmCertificate {
  /// Empty when every joint is certified; else why not.
  std::string reason;
  std::vector<JointCertificate> joints;
  Vec d_bar;  ///< eq. (28) [rad/s²]
  Vec drift;  ///< δ̄ of the held torque [rad/s²]
  /// What the torque limit clips off, as acceleration [rad/s²]. Without a
  /// certificate because of it: what it clips off the first sets (how far the
  /// command asks beyond the limits).
  Vec clipped;
  Vec reference_term;  ///< (age + T) sup|d q̈_d/dt| [rad/s²]
  Vec w_bar;           ///< d̄ + drift + clipped + reference term [rad/s²]
  /// sup |τ_(k+1) − τ_k| / T of the command on the sets [N·m/s]: the slowest
  /// torque-rate limit that applies every command unchanged.
  Vec command_rate;
  /// The largest command_rate over the torque-rate limit (0 without one);
  /// above 1 there is no certificate.
  double rate_over_limit = 0.0;

  bool certified() const { return reason.empty(); }
};

/// Sets in.e_half, in.edot_half from each joint's continuous-time bounds
/// (eqs. 41, 42 at Δ_tight; `bounds` per joint): twice them plus ten times
/// the measurement errors, where a sampled set usually lies.
void StartFromContinuousBounds(const std::vector<RobustnessBounds>& bounds,
                               ArmCertificateInput& in);

/// Why a torque-rate limit may act: the first joint whose command rate
/// [N·m/s] on `where` (a set, the transient) exceeds it; empty when none does.
std::string RateLimitReason(const Vec& command_rate, const Vec& rate_limit, const char* where);

/// Why Levant's differentiator may leave its error set: the first joint
/// whose sup|q̈| `qddot` [rad/s²] on `where` exceeds its L; empty when none does.
std::string LevantLimitReason(const std::vector<SampledMeasurement>& measurement, const Vec& qddot,
                              const char* where);

/// Throws InvalidArgument when the sizes differ or T <= 0.
ArmCertificate CertifyArm(const ArmCertificateInput& in, const CertificateOptions& options = {});

}  // namespace tsm
