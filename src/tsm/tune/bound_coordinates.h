#pragma once
// Search coordinates that straighten the analytic constraints.
// For a law the paper's bounds cover, the tuner's ρ coordinate is a
// fraction of the ρ range meeting eq. (42) at the candidate's k1, k2, β
// (eqs. 33–35 inverted for ρ), and its γ coordinate a fraction of the γ
// range meeting eq. (41) at the resulting Δ: the curved boundaries of the
// analytic constraints become faces of the unit box, so an optimiser meets
// them as bounds rather than as constraints it must learn.
#include <optional>

#include "tsm/common/types.h"
#include "tsm/control/law_descriptor.h"

namespace tsm {

/// What the analytic constraints of one joint depend on besides the gains.
struct JointBoundData {
  double d_bar = 0.0;                         ///< eq. (28) [rad/s²]
  double eta1 = 0.0, eta2 = 0.0, eta3 = 0.0;  ///< margins
  double q_error = 0.0, qdot_error = 0.0;     ///< accuracy specs
};

/// The ρ values in `box` (an interval of (0, 1)) for which Δ = min(Δ1, Δ2)
/// of eqs. (33)–(35) meets eq. (42): |q̃| bound <= q_error. Empty when none.
std::optional<Interval> RhoMeetingQBound(const JointBoundData& j, double k1, double k2, double beta,
                                         const Interval& box);

/// The γ values in `box` for which eq. (41) at Δ meets qdot_error. Empty
/// when none.
std::optional<Interval> GammaMeetingQdotBound(const JointBoundData& j, double delta, double beta,
                                              const Interval& box);

/// Δ = min(Δ1, Δ2) of eqs. (33)–(35).
double PaperDelta(const JointBoundData& j, double k1, double k2, double rho);

}  // namespace tsm
