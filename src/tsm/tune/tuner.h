#pragma once
// The whole tuning method: analytic feasibility, NLopt global
// search, NLopt local polish, Ceres refinement, final verification at the
// search step and at a finer step.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/run_control.h"
#include "tsm/tune/feasibility.h"
#include "tsm/tune/parameterization.h"
#include "tsm/tune/stage_report.h"
#include "tsm/tune/tuning_problem.h"
#include "tsm/tune/tuning_status.h"

namespace tsm {

/// The global stage's optimiser.
enum class GlobalMethod {
  kIsres,  ///< NLopt GN_ISRES (stochastic ranking evolution strategy)
  kCmaes,  ///< pagmo2 CMA-ES with IPOP restarts (tune/evolution_stage.h)
  kXnes,   ///< pagmo2 xNES with IPOP restarts
};

/// "isres", "cmaes", "xnes".
std::string ToString(GlobalMethod m);
/// The method called `name`; empty when there is none.
std::optional<GlobalMethod> ParseGlobalMethod(const std::string& name);
/// Every method's ToString(), in declaration order.
std::vector<std::string> GlobalMethodNames();

struct TuningOptions : RunControl {  ///< stop: at the next candidate; progress: (candidates, cap)
  SearchBox box;
  bool shared_gains = true;
  std::uint64_t seed = 0;
  GlobalMethod global_method = GlobalMethod::kIsres;
  /// Stop a candidate's runs once it must fail or lose (tune/candidate_cutoff.h).
  bool early_stop = false;
  /// Search ρ and γ as fractions of the ranges meeting eqs. (42), (41)
  /// (tune/bound_coordinates.h); only for laws the paper's bounds cover.
  bool bound_coordinates = false;
  int global_evaluations = 200;  ///< simulated evaluations of the global stage, in all
  /// Independent global searches (seeds seed, seed + 7919, ...) sharing
  /// global_evaluations, each followed by a short local search; the best
  /// continues. Several basins hold near-optimal gains.
  int starts = 1;
  int population = 0;          ///< first population of cmaes/xnes (0: 4 + ⌊3 ln m⌋)
  int local_evaluations = 60;  ///< for LN_COBYLA, in all (restarted until spent)
  /// LN_COBYLA again at the verification step (`verify`), from the search's
  /// best: the search step's optimum is not quite the spec step's.
  int polish_evaluations = 0;
  int ceres_iterations = 2;
  /// Choose the answer at the spec's own step (`verify`): the local
  /// search's end and the best candidates of the global stage (at most
  /// Evaluator::kKeep) are simulated there, and the best there goes first.
  /// The search step ranks gains only as far as it resolves their objective,
  /// and the local search may follow where it does not.
  bool spec_step_selection = false;
  double time_budget_s =
      300.0;  ///< wall-clock cap for all stages (binding makes results timing-dependent)
  std::optional<Gains> start;  ///< start point of the global search (default: box centre)
  /// Verification steps: the implementation's own step and a finer one.
  SimulationOptions verify, verify_fine;
};

struct Verification {
  SimulationOptions options;
  Evaluation evaluation;
};

struct TuningResult {
  TuningStatus status = TuningStatus::kNoFeasibleCandidate;
  std::string message;
  FeasibilityReport feasibility;
  std::vector<StageReport> stages;
  std::vector<std::string> ceres_changes;
  std::optional<Gains> gains;              ///< the verified gains (status kOk)
  std::optional<Evaluation> best;          ///< at the search step
  std::vector<Verification> verification;  ///< at verify and verify_fine
  /// Status kNoFeasibleCandidate: the simulated candidate closest to
  /// feasible (least total violation), whose violated constraints say why.
  std::optional<Evaluation> closest;
  int evaluations = 0;
};

TuningResult Tune(const TuningProblem& problem, const TuningOptions& options);

}  // namespace tsm
