#pragma once
// What an identification estimates, as an affine map from the estimated
// parameters ψ to the regressor's φ (tsm/identify/regressor.h): φ = B ψ + c.
//   inertial:   ψ = φ (B = 1): ten parameters per body, then rotor and friction;
//   link_scale: ψ = (s_1 … s_n, rotor, friction): body i is s_i times the prior's π_i;
//   payload:    ψ = (π_p, rotor, friction): a rigid body fixed to the tip link, π_p in
//               the tip link's frame, added to the last body (π_n + T π_p, T the
//               change of frame, linear in π_p).
// Rotor inertias and friction coefficients are estimated as themselves in every mode.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "tsm/identify/inertial_parameters.h"
#include "tsm/identify/regressor.h"

namespace tsm {

enum class EstimatedParameters { kInertial, kLinkScale, kPayload };

struct ParameterMap {
  Eigen::MatrixXd b;                      ///< p × q
  Eigen::VectorXd c;                      ///< p
  Eigen::VectorXd psi0;                   ///< the prior's ψ
  std::vector<std::string> names, units;  ///< per ψ entry
  /// First ψ index of each block of ten that is a rigid body's π (kept
  /// consistent by the log-Cholesky refinement).
  std::vector<int> bodies;
  std::vector<bool> nonnegative;  ///< per ψ entry: bounded below by 0 in the refinement

  int size() const { return static_cast<int>(psi0.size()); }
  Eigen::VectorXd Phi(const Eigen::VectorXd& psi) const { return b * psi + c; }
};

/// π of a body given in frame F, expressed in frame E where p_E = R p_F + t
/// (Ī moved by the parallel-axis theorem with the first moment).
BodyParameters TransformBodyParameters(const BodyParameters& pi, const Eigen::Matrix3d& r,
                                       const Eigen::Vector3d& t);

/// The map of `what` for a chain laid out as `layout`, the prior being φ0.
/// For a payload, (tip_rotation, tip_translation) is the tip link's pose in the
/// last body's frame.
ParameterMap MakeParameterMap(EstimatedParameters what, const RegressorLayout& layout,
                              const Eigen::VectorXd& phi0, const Eigen::Matrix3d& tip_rotation,
                              const Eigen::Vector3d& tip_translation);

std::string ToString(EstimatedParameters what);

}  // namespace tsm
