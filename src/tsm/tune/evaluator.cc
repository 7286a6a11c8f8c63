#include "tsm/tune/evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tsm/tune/candidate_cutoff.h"

namespace tsm {

double RankValue(const Evaluation& e) {
  constexpr double kInfeasible = 1e12;  // above any objective
  double violation = 0.0;
  for (double c : e.constraints) violation += std::isfinite(c) ? std::max(0.0, c) : 1e300;
  if (e.feasible || (e.cut_off && violation == 0.0)) return e.objective;
  const double tier = e.simulated ? 1.0 : 2.0;
  return kInfeasible * (tier + violation / (1.0 + violation));
}

double Evaluator::ObjectiveCutoff() const {
  if (cutoff_ != CutoffMode::kLosers || best_.empty())
    return std::numeric_limits<double>::infinity();
  return best_.front().second.objective;
}

Evaluator::Evaluator(int dimension, int num_constraints, int max_evaluations, double time_budget_s)
    : dimension_(dimension),
      num_constraints_(num_constraints),
      max_evaluations_(max_evaluations),
      time_budget_s_(time_budget_s),
      start_(std::chrono::steady_clock::now()) {}

bool Evaluator::Exhausted() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return evaluations_ >= max_evaluations_ || elapsed >= time_budget_s_ || Stopped();
}

const Evaluation& Evaluator::Evaluate(const std::vector<double>& x, bool cheap_ok) {
  for (const auto& [cx, ce] : cache_) {
    if (cx == x && (ce.simulated || cheap_ok)) return ce;
  }
  bool counted = true;
  Evaluation e = Compute(x, cheap_ok, counted);
  e.simulated = counted;
  if (counted) {
    ++evaluations_;
    Record(x, e);
    if (progress_) progress_(evaluations_, max_evaluations_);
  }
  cache_.emplace_back(x, std::move(e));
  if (cache_.size() > 4) cache_.pop_front();
  return cache_.back().second;
}

void Evaluator::Record(const std::vector<double>& x, const Evaluation& e) {
  if (!e.feasible) {
    if (e.simulated && (!closest_ || RankValue(e) < RankValue(*closest_))) closest_ = e;
    return;
  }
  best_.emplace_back(x, e);
  std::stable_sort(best_.begin(), best_.end(), [](const auto& a, const auto& b) {
    return a.second.objective < b.second.objective;
  });
  if (best_.size() > kKeep) best_.resize(kKeep);
}

StageScope::StageScope(const Evaluator& ev)
    : ev_(ev),
      t0_(std::chrono::steady_clock::now()),
      start_count_(ev.evaluations()),
      had_best_(!ev.best().empty()),
      best_before_(had_best_ ? ev.best().front().second.objective : 0.0) {}

void StageScope::Finish(StageReport& r, std::vector<double>& x) const {
  r.evaluations = ev_.evaluations() - start_count_;
  r.found_feasible = !ev_.best().empty();
  if (r.found_feasible) {
    r.objective = ev_.best().front().second.objective;
    r.improved = !had_best_ || r.objective < best_before_;
    x = ev_.best().front().first;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

TuningEvaluator::TuningEvaluator(const TuningProblem& problem, const Parameterization& param,
                                 int max_evaluations, double time_budget_s)
    : Evaluator(param.size(), problem.NumConstraints(), max_evaluations, time_budget_s),
      problem_(problem),
      param_(param) {}

namespace {

// A smooth stand-in for the max over scenarios and joints: the root mean
// square, which keeps every scenario in the gradient.
double RmsOver(const Evaluation& e, Metric metric, double horizon) {
  double sum = 0.0;
  int count = 0;
  for (const ScenarioOutcome& s : e.scenarios) {
    for (const JointMetrics& m : s.joints) {
      const double v = ValueOr(metric, m, horizon);
      sum += v * v;
      ++count;
    }
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

}  // namespace

Evaluation TuningEvaluator::Compute(const std::vector<double>& x, bool cheap_ok, bool& counted) {
  const Gains gains = param_.ToGains(x);
  const std::vector<double> analytic = problem_.AnalyticConstraints(gains);
  const bool analytic_ok =
      std::all_of(analytic.begin(), analytic.end(), [](double v) { return v <= 0.0; });
  if (cheap_ok && !analytic_ok) {
    counted = false;
    Evaluation e;
    e.gains = gains;
    e.objective = kSkippedObjective;
    e.constraints.assign(problem_.NumConstraints(), 1.0);
    const int per_joint = problem_.NumConstraints() / problem_.dof();
    for (int j = 0; j < problem_.dof(); ++j) {  // the analytic values where they belong
      e.constraints[per_joint * j] = analytic[2 * j];
      e.constraints[per_joint * j + 1] = analytic[2 * j + 1];
    }
    return e;
  }
  const Cutoff stop{cutoff() != CutoffMode::kNone, ObjectiveCutoff()};
  Evaluation e = problem_.Evaluate(gains, nullptr, cutoff() == CutoffMode::kNone ? nullptr : &stop);
  for (const auto& [metric, weight] : problem_.weights.terms())
    e.terms.push_back(std::sqrt(weight) * RmsOver(e, metric, problem_.simulation.horizon));
  return e;
}

}  // namespace tsm
