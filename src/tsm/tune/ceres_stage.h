#pragma once
// Ceres stage: a bounded nonlinear least-squares refinement of the best
// feasible point. Residuals: the Evaluation's least-squares terms (from the
// simulated runs) scaled by their value at the start point, plus a heavy
// penalty on every violated constraint; central numeric derivatives through
// the fixed-step simulation. The Evaluator records the result only when it
// is feasible, so it is kept only if it improves the objective.
#include <vector>

#include "tsm/tune/evaluator.h"
#include "tsm/tune/stage_report.h"

namespace tsm {

/// The most simulated candidates RunCeresStage() spends on m parameters:
/// the start, then per iteration a Jacobian (2m + 1 candidates) for the step
/// and one for each line-search trial.
int CeresStageBudget(int max_iterations, int m);

/// `x` is the start point; on return, the best feasible point so far.
StageReport RunCeresStage(Evaluator& evaluator, std::vector<double>& x, int max_iterations);

}  // namespace tsm
