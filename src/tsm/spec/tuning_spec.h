#pragma once
// The "tuning" section of a problem spec (and the tuning-related "specs"
// fields) resolved into a TuningProblem and TuningOptions.
#include <nlohmann/json.hpp>

#include "tsm/robust/falsify_space.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/tune/pareto_tuner.h"
#include "tsm/tune/tuner.h"

namespace tsm {

/// tuning.falsify: tune, falsify the answer, add the worst case found to
/// the scenarios, tune again from the last answer (study/spec_tuning.h).
struct FalsifyRounds {
  int rounds = 3;     ///< tunings at most
  int budget = 1000;  ///< simulations of each falsification
  FalsifyFamily family = FalsifyFamily::kPiecewiseConstant;
  int segments = 8;
};

struct TuningSetup {
  TuningProblem problem;
  TuningOptions options;
  /// tuning.deployment: the sampled controller the gains are tuned for (the
  /// search and the verification simulate it); empty: the spec's simulation.
  std::optional<SimulationOptions> deployment;
  /// tuning.objectives (and tuning.pareto): the multi-objective task; empty:
  /// the single weighted objective.
  std::optional<ParetoTuningOptions> pareto;
  std::optional<FalsifyRounds> falsify;
  nlohmann::json resolved;  ///< the tuning section with every default filled in
};

/// Builds the tuning problem of `spec` (its "tuning" section, or all
/// defaults when absent). `threads` <= 0 means all cores. Throws SpecError
/// naming the JSON path on bad input.
TuningSetup MakeTuningSetup(const ProblemSpec& spec, int threads);

/// Replaces tuning.seed (`--seed`), in the options and the resolved section.
void SetSeed(std::uint64_t seed, TuningSetup& setup);

/// The spec's own controller gains as a Gains (for comparison and as the
/// global search's start point); empty when the spec lacks a parameter of
/// its law.
std::optional<Gains> SpecGains(const ProblemSpec& spec);

}  // namespace tsm
