#pragma once
// Analytic feasibility first: shrink the search box
// to where the bounds of eqs. (33)–(42) can meet the accuracy specs, or say
// which bound fails everywhere in the box and by how much.
#include <string>
#include <vector>

#include "tsm/tune/tuning_problem.h"

namespace tsm {

struct FeasibilityReport {
  bool feasible = false;
  SearchBox box;                      ///< the shrunk box (== input when nothing shrank)
  std::vector<std::string> shrunk;    ///< one line per shrunk interval, with the reason
  std::vector<std::string> failures;  ///< one line per failing bound (when infeasible)
  std::string reason;                 ///< when infeasible: what kind of failure
};

/// The accuracy specs of `problem` below what a simulation under `options`
/// can resolve on its scenarios (sim/simulation_resolution.h): one line
/// each, naming the spec, its value and the resolution; empty when none.
std::vector<std::string> UnresolvableSpecs(const TuningProblem& problem,
                                           const SimulationOptions& options);

/// For a law whose descriptor has paper_bounds_apply (its box holds k1, k2,
/// rho, beta, gamma). Uses the most favourable corner of the box for each bound: largest k1,
/// k2 and β, smallest γ, and the ρ that minimises Δ2. A bound that fails
/// there fails everywhere in the box.
FeasibilityReport CheckAnalyticFeasibility(const TuningProblem& problem, const SearchBox& box);

/// Infeasible when UnresolvableSpecs(problem, verify) finds any (the finest
/// verification's options); else CheckAnalyticFeasibility for a law the
/// paper's bounds cover, and for any other law (tuned by simulation only)
/// `box` as it is, feasible.
FeasibilityReport FeasibleBox(const TuningProblem& problem, const SearchBox& box,
                              const SimulationOptions& verify);

}  // namespace tsm
