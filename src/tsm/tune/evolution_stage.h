#pragma once
// Global search by an evolution strategy from pagmo2 (CMA-ES or xNES) with
// IPOP restarts: when a run converges (its step size or spread falls below
// tolerance) the search restarts from a fresh random population twice the
// size, until the stage's budget is spent. Candidates are ranked by Deb's
// feasibility rules (RankValue), so the constraints need no penalty weight.
#include <cstdint>
#include <string>
#include <vector>

#include "tsm/tune/evaluator.h"
#include "tsm/tune/stage_report.h"

namespace tsm {

enum class EvolutionStrategy {
  kCmaes,  ///< covariance matrix adaptation (Hansen)
  kXnes,   ///< exponential natural evolution strategy (Glasmachers et al.)
};

/// "cmaes", "xnes".
std::string ToString(EvolutionStrategy s);

/// `x` is the start point (in [0, 1]^m), a member of the first population;
/// on return, the stage's best point. Deterministic for a given `seed`.
/// `population` is the first run's (0: 4 + ⌊3 ln m⌋, Hansen's default).
StageReport RunEvolutionStage(Evaluator& evaluator, std::vector<double>& x, int max_evaluations,
                              std::uint64_t seed, EvolutionStrategy strategy, int population = 0);

}  // namespace tsm
