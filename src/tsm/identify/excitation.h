#pragma once
// Optimal excitation trajectories for identification (Swevers, Ganseman,
// Tükel, De Schutter & Van Brussel, "Optimal robot excitation and
// identification", IEEE T-RA 13(5), 1997): every joint follows a finite
// Fourier series of fundamental ω_f = 2π f_f,
//   q_j(t) = q0_j + Σ_{l=1..L} [ a_jl/(ω_f l) sin(ω_f l t) − b_jl/(ω_f l) cos(ω_f l t) ],
// periodic (so the measurement can be averaged over periods and the
// derivatives are analytic), and the coefficients are chosen to minimise the
// condition number of the column-scaled base regressor stacked over the
// period (Gautier & Khalil, IJRR 11(4), 1992: the excitation criterion that
// Identify() reports, docs/identification.md) subject to the joint position,
// velocity and acceleration limits on the sample instants, tightened by a
// sampling allowance so that they hold between the instants too. NLopt
// searches: ISRES (global, its own constraint handling) then COBYLA (local).
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tsm/common/run_control.h"
#include "tsm/common/types.h"
#include "tsm/identify/regressor.h"
#include "tsm/model/rigid_body_chain.h"
#include "tsm/reference/sinusoid_reference.h"

namespace tsm {

/// One joint-space finite Fourier series (Swevers et al. 1997, above).
struct FourierTrajectory {
  double omega = 0.0;  ///< fundamental ω_f = 2π / period [rad/s]
  Vec q0;              ///< offset per joint [rad]
  /// n × L coefficients of q̇'s cos (a) and sin (b) terms: q̇_j = Σ_l a_jl cos(ω_f l t) +
  /// b_jl sin(ω_f l t) [rad/s].
  Eigen::MatrixXd a, b;

  int joints() const { return static_cast<int>(q0.size()); }
  int harmonics() const { return static_cast<int>(a.cols()); }
  double period() const;  ///< 2π / ω_f [s]
  /// q [rad], q̇ [rad/s] and q̈ [rad/s²] at t [s]: the series and its analytic derivatives,
  ///   q̇_j = Σ_l a_jl cos(ω_f l t) + b_jl sin(ω_f l t),
  ///   q̈_j = Σ_l ω_f l (b_jl cos(ω_f l t) − a_jl sin(ω_f l t)).
  void Evaluate(double t, Vec& q, Vec& qdot, Vec& qddot) const;
  /// The same motion as SinusoidReference terms, q_j = q0_j + Σ_l A_jl sin(ω_f l t + φ_jl)
  /// with A_jl = √(a_jl² + b_jl²)/(ω_f l) [rad] and φ_jl = atan2(−b_jl, a_jl) [rad]: one term
  /// per harmonic.
  std::vector<SinusoidTerm> SinusoidTerms() const;
};

/// What the trajectory must respect. Position limits are the URDF's; the
/// velocity and acceleration limits are the user's.
struct ExcitationLimits {
  Vec lower, upper;               ///< joint position limits [rad]; −inf / +inf: unlimited joint
  Vec velocity;                   ///< bound on |q̇| per joint [rad/s], > 0
  Vec acceleration;               ///< bound on |q̈| per joint [rad/s²], > 0
  double position_margin = 0.05;  ///< kept inside [lower, upper] [rad]
};

/// The series' shape, the regressor's columns and the search's budget.
struct ExcitationOptions
    : RunControl {          ///< stop: at every evaluation; progress: (evaluations, budget)
  double period = 10.0;     ///< one period of the trajectory [s]
  int harmonics = 5;        ///< L
  int design_points = 100;  ///< sample instants per period of the objective and constraints
  /// Offsets per joint [rad]; empty: optimised with the coefficients, within the limits
  /// (an unlimited joint's within [−π, π]).
  Vec q0;
  bool rotor_inertia = false;                                   ///< the regressor's rotor columns
  FrictionColumns friction = FrictionColumns::kViscousCoulomb;  ///< its friction columns
  int evaluations = 3000;        ///< objective evaluations in all (start, global, local)
  double global_share = 0.3;     ///< share of the evaluations given to the global stage
  std::uint64_t seed = 1;        ///< the random start and ISRES
  double rank_tolerance = 1e-6;  ///< pivot ratio of the base-parameter QR (as Identify's)
};

/// Extremes of a trajectory on a grid of instants.
struct ExcitationPeaks {
  Vec q_min, q_max;  ///< [rad]
  Vec qdot;          ///< max |q̇| [rad/s]
  Vec qddot;         ///< max |q̈| [rad/s²]
};

/// What DesignExcitation found.
struct ExcitationResult {
  FourierTrajectory trajectory;              ///< the design
  FourierTrajectory start;                   ///< the random starting trajectory
  double condition_number = 0.0;             ///< of the design's scaled base regressor
  double start_condition_number = 0.0;       ///< of the start's
  int rank = 0;                              ///< base parameters
  std::vector<std::string> base_parameters;  ///< their regressor column names
  /// The design's extremes on 10× the design points.
  ExcitationPeaks peaks;
  int evaluations = 0;  ///< objective evaluations made
  std::uint64_t seed = 0;
  std::string global_termination, local_termination;  ///< NLopt's outcome of each stage
  bool interrupted = false;                           ///< options.stop ended the search
};

/// The instants k T / points, k = 0 … points − 1, of one period T of `trajectory` [s].
std::vector<double> ExcitationInstants(const FourierTrajectory& trajectory, int points);

/// Extremes of `trajectory` on `points` instants per period.
ExcitationPeaks PeaksOf(const FourierTrajectory& trajectory, int points);

/// The columns of the regressor (layout of `layout`) that form a base set on
/// `trajectory` sampled at `points` instants: QR with column pivoting of the
/// stacked, column-scaled rows, pivots above `tolerance` × the largest (as in
/// Identify()). Sorted.
std::vector<int> ExcitationBaseColumns(const RigidBodyChain& chain, const RegressorLayout& layout,
                                       const FourierTrajectory& trajectory, int points,
                                       double tolerance);

/// The condition number σ_max / σ_min of the regressor's `base` columns,
/// each scaled to unit norm, stacked over `points` instants of `trajectory`
/// (Gautier & Khalil 1992); +inf when they are rank-deficient.
double ExcitationConditionNumber(const RigidBodyChain& chain, const RegressorLayout& layout,
                                 const FourierTrajectory& trajectory, int points,
                                 const std::vector<int>& base);

/// Throws InvalidArgument naming the option or limit ("velocity_limit[2]",
/// "q0[0]", "position_margin", "design_points", …) when the sizes disagree or a
/// value is out of range: limits ≤ 0, a position range narrower than twice the
/// margin, a given q0 outside the range less the margin and the sampling
/// allowance, design_points < 4 L, ….
void CheckExcitationInputs(const RigidBodyChain& chain, const ExcitationLimits& limits,
                           const ExcitationOptions& options);

/// Designs the excitation (see the top of this file): a random start with the
/// limits reached, the base-parameter set fixed on it, ISRES on
/// options.global_share of the evaluations, then COBYLA from the best point;
/// the result is the best point that met every constraint. Checks its inputs
/// with CheckExcitationInputs first.
ExcitationResult DesignExcitation(const RigidBodyChain& chain, const ExcitationLimits& limits,
                                  const ExcitationOptions& options);

}  // namespace tsm
