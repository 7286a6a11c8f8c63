#pragma once
// NLopt stages: a global constrained search (GN_ISRES: stochastic ranking
// evolution strategy, which handles the inequality constraints directly)
// and a local polish (LN_COBYLA) from the best feasible point. Failures of
// NLopt (roundoff-limited, forced stop, invalid arguments) become a
// termination message, never an exception.
#include <cstdint>
#include <vector>

#include "tsm/tune/evaluator.h"
#include "tsm/tune/stage_report.h"

namespace tsm {

/// `x` is the start point (in [0, 1]^m); on return, the stage's best point.
StageReport RunNloptGlobal(Evaluator& evaluator, std::vector<double>& x, int max_evaluations,
                           std::uint64_t seed);
/// `initial_step`: COBYLA's first step, as a fraction of the unit box;
/// `xtol_rel`: the relative step at which it ends. When the objective is a
/// maximum of parts (Evaluation::objective_parts) and `x` is feasible, the
/// stage minimises in epigraph form: t subject to every part <= t.
StageReport RunNloptLocal(Evaluator& evaluator, std::vector<double>& x, int max_evaluations,
                          const char* name = "nlopt-local", double initial_step = 0.05,
                          double xtol_rel = 1e-4);

}  // namespace tsm
