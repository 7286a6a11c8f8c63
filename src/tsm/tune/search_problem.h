#pragma once
// What the optimisers search: the tuning problem with its simulated limits
// held a little tighter than the verification holds them, and the
// coordinates x in [0, 1]^m of its parameters. Shared by the single-answer
// tuner and the Pareto search.
#include "tsm/tune/parameterization.h"
#include "tsm/tune/tuner.h"
#include "tsm/tune/tuning_problem.h"

namespace tsm {

/// How much tighter the search holds the simulated limits than the
/// verification.
inline constexpr double kSearchMargin = 1e-3;

/// `problem` with its reference tabulated at the instants of the search's
/// simulations (the same for every candidate and scenario), which changes no
/// result, and its simulated limits (settle deadline, peak torque,
/// chattering budget) kSearchMargin tighter: an optimum sits on such a
/// limit, which the verification's two steps place a little differently.
TuningProblem SearchProblem(const TuningProblem& problem);

/// The coordinates of `box`: plain, or bound coordinates when the options ask
/// for them and the paper's bounds cover the law (tune/bound_coordinates.h).
Parameterization MakeParameterization(const TuningProblem& problem, const TuningOptions& o,
                                      const SearchBox& box);

}  // namespace tsm
