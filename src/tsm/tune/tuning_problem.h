#pragma once
// The tuning problem of a reaching law of eq. (24): choose its per-joint
// parameters and β, γ so that the accuracy specs are met provably (eqs.
// 33–42, for a law whose descriptor says the paper's bounds apply) and
// demonstrably (simulation on every verification scenario), optimising an
// objective measured in simulation. Immutable and thread-safe: Evaluate()
// may be called concurrently.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/thread_pool.h"
#include "tsm/control/law_descriptor.h"
#include "tsm/model/manipulator.h"
#include "tsm/model/torque_limit.h"
#include "tsm/reference/reference.h"
#include "tsm/sim/accuracy_specs.h"
#include "tsm/sim/disturbance.h"
#include "tsm/sim/metrics.h"
#include "tsm/sim/simulation_options.h"
#include "tsm/tune/objective_weights.h"
#include "tsm/tune/parameterization.h"

namespace tsm {

/// When Evaluate() may stop a candidate's runs before the horizon
/// (tune/candidate_cutoff.h).
struct Cutoff;

/// What must hold for a candidate to be accepted.
using TuningSpecs = AccuracySpecs;

/// One verification scenario: the plant, disturbance and initial state a
/// candidate is simulated against.
struct Scenario {
  std::string name;
  std::shared_ptr<const Manipulator> plant;
  Disturbance disturbance;
  Vec q0, qdot0;

  /// True when a simulation against `other` gives bit for bit the same run:
  /// the same plant object, disturbance and initial state (the default
  /// scenarios "spec_disturbance" and "sinusoid_at_bound" coincide when the
  /// spec's disturbance is a sinusoid at its bound).
  bool SameRunAs(const Scenario& other) const;
};

/// Metrics of one candidate on one scenario.
struct ScenarioOutcome {
  std::string scenario;
  bool ok = false;       ///< simulation reached the horizon
  bool stopped = false;  ///< cut off early: `joints` hold lower bounds
  std::string status;    ///< simulation status
  std::vector<JointMetrics> joints;
  bool meets_specs = false;
};

/// A candidate's evaluation. Constraint values are <= 0 when satisfied and
/// scaled so that 1 means "100 % over the limit".
struct Evaluation {
  Gains gains;
  bool analytic_ok = false;  ///< eqs. (41), (42) meet the specs (true when they do not apply)
  bool simulated = false;    ///< false when skipped because analytic_ok is false
  bool feasible = false;
  /// A run was cut off (false for a full evaluation): never feasible; the
  /// objective and constraint values are lower bounds on the full ones.
  bool cut_off = false;
  double objective = 0.0;
  /// ObjectiveParts() over every scenario and joint: a minimax objective's
  /// pieces, which a local method can model one by one (epigraph form).
  std::vector<double> objective_parts;
  std::vector<double> constraints;
  std::vector<std::string> constraint_names;
  std::vector<ScenarioOutcome> scenarios;
  /// tuning.deployment.certified: why the candidate has no certificate ("" when it has one).
  std::string certificate_reason;
  /// Least-squares terms for the Ceres stage (their squares sum to a smooth
  /// stand-in for the objective).
  std::vector<double> terms;
};

struct TuningProblem {
  const LawDescriptor* law = nullptr;  ///< the law tuned (control/law_registry.h)
  std::shared_ptr<const Manipulator> nominal;
  std::shared_ptr<const Reference> reference;
  TorqueLimit torque_limit = TorqueLimit::None(0);
  Vec d_bar;  ///< lumped acceleration-level bound per joint
  /// |q − q_d| <= r where d̄ holds [rad] (torque-level bounds); empty: everywhere
  Vec region_radius;
  /// tuning.deployment.certified: the certified bound of the sampled law
  /// (tune/candidate_certificate.h) must meet q_error and qdot_error; its
  /// grid per axis (a coarser grid is cheaper and still sound, a little looser).
  bool require_certificate = false;
  int certificate_cells = 128;
  Vec eta1, eta2, eta3;  ///< margins
  TuningSpecs specs;
  ObjectiveWeights weights;
  std::vector<Scenario> scenarios;
  SimulationOptions simulation;  ///< the implementation under test (search step)
  double final_window = 1.5;
  double hf_cutoff_hz = 50.0;
  /// Runs the distinct scenarios of one candidate in parallel; null: on the
  /// caller's thread. Shared by copies of the problem.
  std::shared_ptr<ThreadPool> pool;

  int dof() const { return nominal->dof(); }
  /// Number of constraints Evaluate() returns.
  int NumConstraints() const;
  /// Analytic and simulated constraints and the objective. Never throws for
  /// a numerical failure: a diverging simulation makes the candidate
  /// infeasible. With `cutoff`, runs stop once the candidate must fail or
  /// lose (Evaluation::cut_off).
  Evaluation Evaluate(const Gains& gains, const SimulationOptions* options = nullptr,
                      const Cutoff* cutoff = nullptr) const;
  /// Whether the paper's bounds (eqs. 33–42) hold for the law.
  bool HasAnalyticBounds() const { return law->paper_bounds_apply; }
  /// Whether they constrain the search: not for a certified deployment,
  /// whose sampled law the certified bound covers and eqs. (41)–(42),
  /// which are of the continuous law, do not.
  bool UsesContinuousBounds() const { return HasAnalyticBounds() && !require_certificate; }
  /// Analytic part only (eqs. 33–42): constraint values per joint for the
  /// q̃ and q̃̇ bounds; empty when they do not constrain the search.
  std::vector<double> AnalyticConstraints(const Gains& gains) const;
};

}  // namespace tsm
