#pragma once
// The certified ultimate bound of one joint under the sampled law
// (docs/sampled_certificate.md): a union of grid cells S of the (q̃, q̃̇)
// plane with F^m(S) ⊆ S for the one-sample map F (design/sampled_error_map.h)
// taken m times (m = `steps`: a cell then moves far enough for the grid to
// see it turn back; the states in between lie in F^j(S), j < m),
// on a domain box whose own extent bounds what the measurement errors and
// the command can be while the state stays in it. Found by closing the set
// from the origin (design/invariant_paving.h), doubling the domain while the
// closure escapes it, then shrinking the domain around the set found (finer
// cells, smaller error bounds) while the result improves.
#include <memory>
#include <optional>
#include <string>

#include "tsm/common/thread_pool.h"
#include "tsm/design/invariant_paving.h"
#include "tsm/design/levant_error_set.h"
#include "tsm/design/sampled_error_map.h"

namespace tsm {

/// How the law's input differs from the state at the sample (per joint).
struct SampledMeasurement {
  double e_error = 0.0;     ///< fixed bound on |q̃^m − q̃| (encoder, noise) [rad]
  double edot_error = 0.0;  ///< fixed bound on |q̃̇^m − q̃̇| (noise, estimate noise) [rad/s]
  /// How old the law's input may be at the sample [s]: the whole samples of
  /// delay, rounded up (a fractional delay applies the previous command first).
  double age = 0.0;
  /// The q̇ estimate's lag [s]: its error is at most lag · sup|q̈| (plus
  /// edot_error); 0 for a measured q̇.
  double velocity_lag = 0.0;
  /// The part of the estimate's error it keeps from one sample to the next
  /// (1 − α of a first-order filter, 0 for a backward difference): the
  /// transient's lag error follows L' = ρ L + (1 − ρ) lag · sup|q̈|.
  double velocity_memory = 0.0;
  double qddot_ref = 0.0;  ///< sup |q̈_d| [rad/s²], for the lag term
  /// A fractional delay: inside a sample the command applied switches from
  /// the one before to the one `age` old.
  bool command_switches = false;
  /// q̇ from Levant's differentiator: edot_error is its steady error, which
  /// holds while |q̈| <= its L (checked on the set and along the transient).
  std::optional<LevantDifferentiator> levant;
};

struct CertificateOptions {
  /// The grid of each paving per axis; 0: 256 √(1 ms / T), within [256,
  /// 768]. The closure's excess over the true set grows as the cell over the
  /// motion in one sample, so a shorter period needs finer cells.
  int cells = 0;
  /// Samples per closure step m: the first that certifies of m, 4m, 16m
  /// (one step is tightest where the law is steep; more steps certify slow
  /// laws whose cells turn back only after several samples).
  int steps = 1;
  int max_rounds = 40;               ///< pavings per joint, all attempts
  double max_half_width_e = 1e3;     ///< [rad]: beyond it there is no certificate
  double max_half_width_edot = 1e4;  ///< [rad/s]
  double improvement = 0.01;         ///< stop shrinking when the bound improves less
  /// Certifies an arm's joints in parallel (CertifyArm); null: one after another.
  ThreadPool* pool = nullptr;
  /// CertifyArm: after the first round whose sets hold with the w̄ they
  /// used, certify again with the w̄ they need (a little tighter); false:
  /// keep that round (as sound, about half the cost).
  bool refine_coupling = true;
};

struct JointCertificate {
  bool certified = false;
  std::string reason;  ///< why not, when not certified
  /// sup |q̃|, |q̃̇| and |s| from a sample in S on, between samples too
  double q_error = 0.0;         ///< [rad]
  double qdot_error = 0.0;      ///< [rad/s]
  double s = 0.0;               ///< [rad]
  double command = 0.0;         ///< sup |u| of the law over the domain [rad/s²]
  double accel = 0.0;           ///< sup |ë| = command + w̄ over the domain [rad/s²]
  double command_on_set = 0.0;  ///< sup |u| over S (what the state uses once in S)
  /// sup |u_(k+1) − u_k| over S [rad/s²]; 0 until CommandStepOnSet fills it in
  double command_step = 0.0;
  MeasurementError measurement;  ///< the input errors used (domain included)
  Box2 domain{Enclosure(0.0), Enclosure(0.0)};
  int rounds = 0;                     ///< pavings computed
  int steps = 1;                      ///< m of the closure
  int cells = 0;                      ///< cells of S
  std::shared_ptr<const Paving> set;  ///< S (null when not certified)
};

/// The input errors and the command bound on the domain box ±(e_half,
/// edot_half): the fixed point of sup|u| over inputs within the errors,
/// whose age and lag terms grow with sup|ë| = sup|u| + w̄. False when that
/// does not settle (the errors grow with the command without bound).
bool DomainBounds(const SampledErrorMap& map, const SampledMeasurement& meas, double e_half,
                  double edot_half, MeasurementError& error, double& command);

/// sup |u_(k+1) − u_k| of the law from a sample in c's set to the next (its
/// `map`): over each cell, the range of u on the hull of the cell and its image.
double CommandStepOnSet(const SampledErrorMap& map, const JointCertificate& c);

/// The certificate of one joint, starting from the domain ±(e_half, edot_half).
JointCertificate CertifyJoint(const SampledErrorMap& map, const SampledMeasurement& meas,
                              double e_half, double edot_half,
                              const CertificateOptions& options = {});

}  // namespace tsm
