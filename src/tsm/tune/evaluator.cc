#include "tsm/tune/evaluator.h"

#include <algorithm>

namespace tsm {

Evaluator::Evaluator(const TuningProblem& problem, const Parameterization& param,
                     int max_evaluations, double time_budget_s)
    : problem_(problem),
      param_(param),
      max_evaluations_(max_evaluations),
      time_budget_s_(time_budget_s),
      start_(std::chrono::steady_clock::now()) {}

bool Evaluator::Exhausted() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return evaluations_ >= max_evaluations_ || elapsed >= time_budget_s_;
}

const Evaluation& Evaluator::Evaluate(const std::vector<double>& x, bool skip_infeasible_analytic) {
  for (const auto& [cx, ce] : cache_) {
    if (cx == x && (ce.simulated || skip_infeasible_analytic)) return ce;
  }
  const Gains gains = param_.ToGains(x);
  Evaluation e;
  const std::vector<double> analytic = problem_.AnalyticConstraints(gains);
  const bool analytic_ok =
      std::all_of(analytic.begin(), analytic.end(), [](double v) { return v <= 0.0; });
  if (skip_infeasible_analytic && !analytic_ok) {
    e.gains = gains;
    e.objective = kSkippedObjective;
    e.constraints.assign(problem_.NumConstraints(), 1.0);
    // Keep the analytic values where they belong (the first two of each joint's group).
    const int per_joint = problem_.NumConstraints() / problem_.dof();
    for (int j = 0; j < problem_.dof(); ++j) {
      e.constraints[per_joint * j] = analytic[2 * j];
      e.constraints[per_joint * j + 1] = analytic[2 * j + 1];
    }
  } else {
    e = problem_.Evaluate(gains);
    ++evaluations_;
    Record(x, e);
  }
  cache_.emplace_back(x, std::move(e));
  if (cache_.size() > 4) cache_.pop_front();
  return cache_.back().second;
}

void Evaluator::Record(const std::vector<double>& x, const Evaluation& e) {
  if (!e.feasible) return;
  best_.emplace_back(x, e);
  std::stable_sort(best_.begin(), best_.end(), [](const auto& a, const auto& b) {
    return a.second.objective < b.second.objective;
  });
  if (best_.size() > kKeep) best_.resize(kKeep);
}

}  // namespace tsm
