#pragma once
// The analytic design of a controller, per joint: the paper's bounds
// (eqs. 33–35, 41, 42), the inverse design, settling-time figures
// (eqs. 8, 10) and our tighter bound, from plain per-joint inputs.
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/design/inverse_design.h"
#include "tsm/design/robustness_bounds.h"

namespace tsm {

/// Everything the analysis needs, n joints each.
struct DesignInput {
  Vec d_bar;                ///< lumped bound on |M0⁻¹(τ_d − F)| [rad/s²] (eq. 28)
  Vec k1, k2, rho;          ///< continuous law (45)
  Vec beta, gamma;          ///< sliding surface (13)
  Vec eta1, eta2, eta3;     ///< margins, eqs. (29), (30), (40)
  Vec q_error, qdot_error;  ///< accuracy specs [rad], [rad/s]
  Vec e0, edot0;            ///< initial tracking error q(0) − q_d(0) and its rate
  Vec signal_bound;         ///< Σ of the disturbance signals' bounds at the declared level
  /// The declared bound when it is at the acceleration level (then compared
  /// with signal_bound); empty at the torque level.
  std::optional<Vec> declared_acceleration_bound;
  /// The nominal model differs from the plant at the acceleration level: the
  /// model error F must be inside the declared bound.
  bool unmodelled_model_error = false;

  int dof() const { return static_cast<int>(d_bar.size()); }
};

struct JointAnalysis {
  JointDesign design;   ///< gains, margins and the lumped bound d̄ used
  double signal_bound;  ///< Σ of the declared signal bounds at the spec's level
  RobustnessBounds bounds;
  InverseDesign inverse;
  double reach_time_bound;               ///< eq. (10) for the reaching law (17) from s(0)
  double sliding_time_bound;             ///< eq. (8) along s = 0 from |q̃(0)|
  bool meets_q_error, meets_qdot_error;  ///< the paper's bounds meet the specs
};

struct Analysis {
  std::vector<JointAnalysis> joints;
  std::vector<std::string> warnings;
};

/// Throws DesignError (naming the field and joint) when the margins violate
/// η1 < k1, η2 < k2, 0 < η3 < β or a gain or spec is out of range.
Analysis Analyze(const DesignInput& input);

}  // namespace tsm
