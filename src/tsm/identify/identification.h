#pragma once
// Identification of a serial arm's inertial parameters, rotor inertias and
// joint friction from measured (q, q̇, q̈, τ) (docs/identification.md):
//  1. the regressor rows of every sample (tsm/identify/regressor.h), with
//     columns scaled to unit norm, folded per joint into R factors;
//  2. the base parameters: QR with column pivoting of the stacked factor,
//     its numerical rank, the columns the data cannot tell apart, and the
//     condition number of the base regressor (the excitation's quality);
//  3. a weighted linear estimate (each joint weighted by the inverse of its
//     ordinary-least-squares residual, Gautier & Poignet 2001), regularised
//     toward the prior (the URDF's values), each parameter's torque taken as
//     the URDF's to within prior_torque, however long the logs;
//  4. a Ceres refinement of the same cost over the log-Cholesky parameters
//     of every body (physically consistent by construction, Rucker & Wensing
//     2022), rotor inertias and friction coefficients bounded below by 0;
//  5. standard deviations from the data alone: the sandwich H⁺ Ω H⁺ on the
//     identifiable subspace, Ω the Newey–West covariance of the scores
//     (correlated neighbours of filtered samples counted), widened by how far
//     the prior and the refinement moved the estimate from the data's; and
//     the prior's share of each estimate's variance;
//  optionally, between 3 and 4, Huber's robust loss by iteratively reweighted
//  least squares, against outlier samples.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/identify/parameter_map.h"
#include "tsm/identify/regressor.h"
#include "tsm/model/friction.h"
#include "tsm/model/rigid_body_chain.h"

namespace tsm {

/// Measured samples: rows = samples, columns = joints.
struct MotionSamples {
  Eigen::MatrixXd q, qdot, qddot, tau;
  long size() const { return q.rows(); }
};

struct IdentificationOptions {
  /// What is estimated of the bodies (tsm/identify/parameter_map.h).
  EstimatedParameters parameters = EstimatedParameters::kInertial;
  /// For a payload: the tip link's pose in the last body's frame (p_body = R p_tip + t).
  Eigen::Matrix3d tip_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d tip_translation = Eigen::Vector3d::Zero();
  bool rotor_inertia = false;
  FrictionColumns friction = FrictionColumns::kViscousCoulomb;
  Vec coulomb_velocity;  ///< sign smoothing per joint [rad/s]; empty = exact sign
  /// The prior: each parameter's torque (RMS over the samples) is the URDF's to
  /// within this [N·m], independent of the number of samples.
  double prior_torque = 1.0;
  /// Huber's threshold c in robust standard deviations (1.345: 95 % efficiency on
  /// Gaussian noise); 0 = plain least squares.
  double huber_threshold = 0.0;
  bool refine = true;  ///< the Ceres stage (physical consistency)
  int refine_iterations = 200;
  /// A column whose pivot is below this fraction of the largest is not identifiable.
  double rank_tolerance = 1e-6;
  /// Lag L of the Newey–West covariance [samples]: residuals up to L samples apart
  /// count as correlated (a low-pass filter's doing); 0: independent samples.
  int correlation_lag = 0;
  /// The samples are logs end to end: the first sample of each log after the first.
  /// Residuals of different logs are independent.
  std::vector<long> log_starts;
};

/// One estimated parameter.
struct ParameterEstimate {
  std::string name, unit;
  double prior = 0.0;  ///< the URDF's value (0 for friction)
  double estimate = 0.0;
  /// Of `estimate`, from the data alone (the prior taken as no information),
  /// correlated samples included; NaN when not identifiable: the data do not bound it.
  double std_dev = 0.0;
  /// The prior's share of the linear estimate's variance, in [0, 1]: 0 the data's
  /// estimate, 1 the URDF's value (its error, which std_dev does not hold, the URDF's).
  double prior_share = 0.0;
  bool identifiable = true;  ///< among the base parameters' pivots
};

struct IdentificationResult {
  RigidBodyChain chain;  ///< the identified kinematics-preserving chain
  Friction friction;     ///< the identified friction (zero columns = not estimated)
  std::vector<ParameterEstimate> parameters;
  int rank = 0;                             ///< base parameters
  double condition_number = 0;              ///< of the column-scaled base regressor
  std::vector<std::string> unidentifiable;  ///< columns outside the base set
  bool refined = false;                     ///< the Ceres stage ran and its solution is usable
  std::string refine_summary;               ///< Ceres' one-line report
  RegressorLayout layout;                   ///< the columns of φ
  Eigen::VectorXd linear_estimate;          ///< φ of the linear estimate, before the refinement
  double sigma_linear = 0.0;                ///< weighted RMS residual of the linear estimate [N·m]
};

/// Estimates from `samples` with `prior` as the starting point and regulariser.
IdentificationResult Identify(const RigidBodyChain& prior, const Friction& prior_friction,
                              const MotionSamples& samples, const IdentificationOptions& options);

/// Per-joint statistics of the torque residual τ_measured − τ_model.
struct ResidualStatistics {
  Vec rms, p99, p999, max;  ///< [N·m]
};
/// τ of the model (chain + friction) at each sample: samples x joints [N·m].
Eigen::MatrixXd PredictedTorque(const RigidBodyChain& chain, const Friction& friction,
                                const MotionSamples& samples);
/// The residual of the model (chain + friction) on the samples.
ResidualStatistics TorqueResidual(const RigidBodyChain& chain, const Friction& friction,
                                  const MotionSamples& samples);
/// The residual of τ = Y φ on the samples, for any φ (a rigid body's or not).
ResidualStatistics RegressorResidual(const RigidBodyChain& chain, const RegressorLayout& layout,
                                     const Eigen::VectorXd& phi, const MotionSamples& samples);

}  // namespace tsm
