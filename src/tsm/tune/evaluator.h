#pragma once
// The optimisers' view of a tuning problem: x in [0, 1]^m → Evaluation,
// with a small cache (NLopt asks for the objective and the constraints of
// the same x separately), an evaluation and time budget, and a record of the
// best feasible candidates seen, in evaluation order (deterministic).
#include <chrono>
#include <deque>
#include <vector>

#include "tsm/tune/parameterization.h"
#include "tsm/tune/tuning_problem.h"

namespace tsm {

class Evaluator {
 public:
  /// `max_evaluations` simulated evaluations and `time_budget_s` seconds in all.
  Evaluator(const TuningProblem& problem, const Parameterization& param, int max_evaluations,
            double time_budget_s);

  /// Evaluates x. When `skip_infeasible_analytic` and the analytic bounds
  /// fail, no simulation is run: the simulated constraints are reported as
  /// violated (1.0) and the objective as kSkippedObjective.
  const Evaluation& Evaluate(const std::vector<double>& x, bool skip_infeasible_analytic = true);

  bool Exhausted() const;
  int evaluations() const { return evaluations_; }
  /// Best feasible candidates so far, best first (at most kKeep).
  const std::vector<std::pair<std::vector<double>, Evaluation>>& best() const { return best_; }
  const Parameterization& param() const { return param_; }
  const TuningProblem& problem() const { return problem_; }

  static constexpr double kSkippedObjective = 1e12;
  static constexpr size_t kKeep = 5;

 private:
  void Record(const std::vector<double>& x, const Evaluation& e);

  const TuningProblem& problem_;
  const Parameterization& param_;
  int max_evaluations_;
  double time_budget_s_;
  std::chrono::steady_clock::time_point start_;
  int evaluations_ = 0;
  std::deque<std::pair<std::vector<double>, Evaluation>> cache_;
  std::vector<std::pair<std::vector<double>, Evaluation>> best_;
};

}  // namespace tsm
