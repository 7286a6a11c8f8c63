#pragma once
// The optimisers' view of a problem: x in [0, 1]^m → Evaluation (objective,
// constraints <= 0, least-squares terms), with a small cache (NLopt asks for
// the objective and the constraints of the same x separately), an
// evaluation and time budget, and the best feasible candidates seen, in
// evaluation order (deterministic). The optimiser stages see only this
// interface, so they can be tested on problems with a known optimum.
#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "tsm/tune/parameterization.h"
#include "tsm/tune/stage_report.h"
#include "tsm/tune/tuning_problem.h"

namespace tsm {

/// Which runs a stage lets the evaluator stop early (tune/candidate_cutoff.h).
enum class CutoffMode {
  kNone,         ///< full runs (stages that differentiate)
  kConstraints,  ///< stop a run once it must violate a constraint
  kLosers,       ///< also once it must lose to the best feasible candidate
};

/// A total order for population methods, by Deb's feasibility rules: a
/// feasible candidate (or a cut-off loser) ranks by its objective, below
/// every infeasible one; simulated infeasible candidates rank by their total
/// violation, below every analytically infeasible (unsimulated) one.
double RankValue(const Evaluation& e);

class Evaluator {
 public:
  /// `max_evaluations` full evaluations and `time_budget_s` seconds in all.
  Evaluator(int dimension, int num_constraints, int max_evaluations, double time_budget_s);
  virtual ~Evaluator() = default;

  /// Evaluates x (cached). `cheap_ok`: the implementation may skip the
  /// expensive part when a cheap test already shows x infeasible; it then
  /// returns objective kSkippedObjective and does not count an evaluation.
  const Evaluation& Evaluate(const std::vector<double>& x, bool cheap_ok = true);

  int dimension() const { return dimension_; }
  int num_constraints() const { return num_constraints_; }
  bool Exhausted() const;
  int evaluations() const { return evaluations_; }
  void set_cutoff(CutoffMode mode) { cutoff_ = mode; }
  /// Exhausted() once `*stop` is set (Ctrl-C); may be null.
  void set_stop(const std::atomic<bool>* stop) { stop_ = stop; }
  bool Stopped() const { return stop_ && stop_->load(); }
  /// Called after each counted evaluation with (evaluations, max_evaluations).
  void set_progress(std::function<void(int, int)> progress) { progress_ = std::move(progress); }
  int max_evaluations() const { return max_evaluations_; }
  /// Best feasible candidates so far, best first (at most kKeep).
  const std::vector<std::pair<std::vector<double>, Evaluation>>& best() const { return best_; }
  /// The simulated infeasible candidate of least total violation so far (the
  /// first of equals): what stood in the way when none was feasible.
  const std::optional<Evaluation>& closest() const { return closest_; }

  static constexpr double kSkippedObjective = 1e12;
  static constexpr size_t kKeep = 5;

 protected:
  /// The evaluation proper; set `counted` false when it was skipped cheaply.
  virtual Evaluation Compute(const std::vector<double>& x, bool cheap_ok, bool& counted) = 0;
  CutoffMode cutoff() const { return cutoff_; }
  /// The objective a run must beat to be worth finishing (kLosers and a
  /// feasible candidate known; else infinity).
  double ObjectiveCutoff() const;

 private:
  void Record(const std::vector<double>& x, const Evaluation& e);

  int dimension_, num_constraints_;
  int max_evaluations_;
  double time_budget_s_;
  std::chrono::steady_clock::time_point start_;
  int evaluations_ = 0;
  CutoffMode cutoff_ = CutoffMode::kNone;
  const std::atomic<bool>* stop_ = nullptr;
  std::function<void(int, int)> progress_;
  std::deque<std::pair<std::vector<double>, Evaluation>> cache_;
  std::vector<std::pair<std::vector<double>, Evaluation>> best_;
  std::optional<Evaluation> closest_;
};

/// Bookkeeping of one optimiser stage: what the evaluator looked like at its
/// start, and the stage's report at its end.
class StageScope {
 public:
  explicit StageScope(const Evaluator& ev);
  /// True once the evaluator is exhausted or this stage has spent
  /// `max_evaluations` simulated candidates.
  bool Spent(int max_evaluations) const {
    return ev_.Exhausted() || ev_.evaluations() - start_count_ >= max_evaluations;
  }
  /// Fills evaluations, found_feasible, objective, improved and seconds of
  /// `r`, and moves `x` to the best feasible point when there is one.
  void Finish(StageReport& r, std::vector<double>& x) const;

 private:
  const Evaluator& ev_;
  std::chrono::steady_clock::time_point t0_;
  int start_count_;
  bool had_best_;
  double best_before_;
};

/// The tuning problem seen through a parameterisation. Least-squares terms:
/// sqrt(w)·RMS over scenarios and joints of each weighted objective metric.
class TuningEvaluator final : public Evaluator {
 public:
  TuningEvaluator(const TuningProblem& problem, const Parameterization& param, int max_evaluations,
                  double time_budget_s);
  const Parameterization& param() const { return param_; }

 protected:
  Evaluation Compute(const std::vector<double>& x, bool cheap_ok, bool& counted) override;

 private:
  const TuningProblem& problem_;
  const Parameterization& param_;
};

}  // namespace tsm
