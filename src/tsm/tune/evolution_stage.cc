#include "tsm/tune/evolution_stage.h"

#include <algorithm>
#include <cmath>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

namespace tsm {
namespace {

// Initial step, as a fraction of the unit box: wide enough to see the box.
constexpr double kSigma0 = 0.3;
// A run has converged once its steps are below 0.1 % of the box.
constexpr double kXtol = 1e-3;
// Unsimulated (analytically infeasible) candidates are free, but not endless.
constexpr int kCallsPerEvaluation = 20;

struct BudgetSpent {};

// The evaluator as a pagmo user-defined problem on [0, 1]^m.
struct Problem {
  struct Budget {
    Evaluator* evaluator = nullptr;
    const StageScope* scope = nullptr;
    int max_evaluations = 0;
    long calls = 0, max_calls = 0;
  };
  Budget* budget = nullptr;
  unsigned dimension = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    Evaluator& ev = *budget->evaluator;
    if (budget->scope->Spent(budget->max_evaluations) || ++budget->calls > budget->max_calls) {
      throw BudgetSpent{};
    }
    return {RankValue(ev.Evaluate(x))};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
};

pagmo::algorithm MakeAlgorithm(EvolutionStrategy s, unsigned seed) {
  constexpr unsigned kGenerations = 1000000;  // runs end by tolerance or budget
  if (s == EvolutionStrategy::kXnes) {
    return pagmo::algorithm(
        pagmo::xnes(kGenerations, -1, -1, -1, kSigma0, 0.0, kXtol, false, true, seed));
  }
  return pagmo::algorithm(
      pagmo::cmaes(kGenerations, -1, -1, -1, -1, kSigma0, 0.0, kXtol, false, true, seed));
}

}  // namespace

std::string ToString(EvolutionStrategy s) {
  return s == EvolutionStrategy::kXnes ? "xnes" : "cmaes";
}

StageReport RunEvolutionStage(Evaluator& ev, std::vector<double>& x, int max_evaluations,
                              std::uint64_t seed, EvolutionStrategy strategy, int population) {
  const StageScope scope(ev);
  StageReport r;
  r.name = "evolution";
  const unsigned m = static_cast<unsigned>(x.size());
  const unsigned lambda0 = population > 0
                               ? static_cast<unsigned>(std::max(5, population))
                               : 4 + static_cast<unsigned>(std::floor(3.0 * std::log(m)));
  r.algorithm = strategy == EvolutionStrategy::kXnes ? "xNES" : "CMA-ES";
  Problem::Budget budget{&ev, &scope, max_evaluations, 0,
                         static_cast<long>(kCallsPerEvaluation) * max_evaluations};
  const pagmo::problem problem(Problem{&budget, m});
  int runs = 0;
  unsigned lambda = lambda0;
  try {
    for (;; ++runs, lambda *= 2) {
      const unsigned run_seed = static_cast<unsigned>(seed + 7919u * runs);
      pagmo::population pop(problem, 0u, run_seed);
      if (runs == 0) pop.push_back(x);
      while (pop.size() < lambda) pop.push_back(pop.random_decision_vector());
      MakeAlgorithm(strategy, run_seed).evolve(pop);
    }
  } catch (const BudgetSpent&) {
    r.termination = "pagmo2, IPOP: budget spent in run " + std::to_string(runs + 1) +
                    " (population " + std::to_string(lambda) + ", first " +
                    std::to_string(lambda0) + ")";
  } catch (const std::exception& e) {
    r.termination = std::string("failure: ") + e.what();
  }
  scope.Finish(r, x);
  return r;
}

}  // namespace tsm
