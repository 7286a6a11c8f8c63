#pragma once
// Multi-objective search by pagmo2's NSGA-II on [0, 1]^m, with a
// population evaluated in parallel on the project's thread pool (pagmo's
// member batch evaluator). Constraints enter by a documented penalty:
// an infeasible candidate's every objective is kInfeasibleObjective plus its
// total violation, so every feasible candidate dominates it and infeasible
// ones rank by violation (Deb's rules for several objectives). The search
// sees only MultiObjectiveProblem, so it can be tested on ZDT problems.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tsm/common/run_control.h"
#include "tsm/common/thread_pool.h"

namespace tsm {

/// One candidate's objectives (minimised) and total constraint violation.
struct ObjectiveValues {
  std::vector<double> objectives;
  double violation = 0.0;  ///< Σ max(0, constraint); 0: feasible
  bool feasible() const { return violation == 0.0; }
};

/// What the Pareto search optimises: thread-safe Evaluate on [0, 1]^m.
class MultiObjectiveProblem {
 public:
  virtual ~MultiObjectiveProblem() = default;
  virtual int dimension() const = 0;
  virtual int num_objectives() const = 0;
  virtual ObjectiveValues Evaluate(const std::vector<double>& x) const = 0;
};

struct ParetoOptions
    : RunControl {      ///< stop: after the generation; progress: (evaluations, planned)
  int population = 64;  ///< a multiple of 4, at least 8 (NSGA-II's tournament)
  int generations = 50;
  std::uint64_t seed = 0;
  /// Evaluates a generation's candidates in parallel; null: one by one.
  std::shared_ptr<ThreadPool> pool;
  /// A start point (e.g. the spec's own gains) put in the first population.
  std::vector<double> start;
};

struct ParetoPoint {
  std::vector<double> x;
  ObjectiveValues value;
};

struct ParetoResult {
  std::vector<ParetoPoint> front;  ///< feasible, non-dominated, sorted by the first objective
  int evaluations = 0;
  int generations = 0;  ///< generations run
  bool interrupted = false;
};

/// Penalty base of an infeasible candidate's objectives (above any objective).
constexpr double kInfeasibleObjective = 1e12;

/// NSGA-II (crossover 0.95, η_c 10, mutation 1/m, η_m 50: pagmo's defaults
/// but the mutation rate). The same problem and options give the same front
/// whatever the pool's size.
ParetoResult RunNsga2(const MultiObjectiveProblem& problem, const ParetoOptions& options);

/// The indices of the points of `objectives` no other one dominates (ties
/// keep the first), in input order.
std::vector<size_t> NonDominated(const std::vector<std::vector<double>>& objectives);

}  // namespace tsm
