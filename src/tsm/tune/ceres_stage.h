#pragma once
// Ceres stage: a bounded nonlinear least-squares refinement of the best
// feasible point. Residuals come from the simulated runs (objective terms
// scaled by their value at the start point, plus a heavy penalty on every
// violated constraint), with central numeric derivatives through the
// fixed-step simulation. The result is kept only if it is feasible and
// improves the objective (the Evaluator records it only then).
#include <string>
#include <vector>

#include "tsm/tune/evaluator.h"
#include "tsm/tune/stage_report.h"

namespace tsm {

struct CeresStageResult {
  StageReport report;
  std::vector<std::string> changes;  ///< "k2: 5.1 -> 4.8" per changed parameter, when kept
};

CeresStageResult RunCeresStage(Evaluator& evaluator, std::vector<double>& x, int max_iterations);

}  // namespace tsm
