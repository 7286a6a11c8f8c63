#pragma once
// The analytic design of a problem spec, per joint: the paper's bounds
// (eqs. 33–35, 41, 42), the inverse design, settling-time figures
// (eqs. 8, 10) and our tighter bound.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/design/inverse_design.h"
#include "tsm/design/robustness_bounds.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {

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

/// The lumped acceleration-level bound d̄ of the spec: "bound" at level
/// "acceleration", or Σ_j |M0⁻¹|_ij (D_j + ω_j) along q_d at level "torque".
Vec LumpedDisturbanceBound(const ProblemSpec& spec);

/// Throws SpecError when the spec lacks the continuous law's gains (k1, k2,
/// rho) or the margins violate η1 < k1, η2 < k2, 0 < η3 < β.
Analysis Analyze(const ProblemSpec& spec);

/// The "joints" array of `analyze --json` (the contract of README).
nlohmann::json ToJson(const Analysis& analysis);
/// Human-readable table.
std::string FormatAnalysisTable(const ProblemSpec& spec, const Analysis& analysis);

}  // namespace tsm
