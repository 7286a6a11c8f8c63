#include "tsm/tune/ceres_stage.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tsm {
namespace {

constexpr double kPenalty = 100.0;
constexpr int kLineSearchTrials = 2;

class Residuals {
 public:
  Residuals(Evaluator* ev, const Evaluation& start) : ev_(ev) {
    for (double t : start.terms) scale_.push_back(std::max(1e-9, std::fabs(t)));
  }
  int size() const { return static_cast<int>(scale_.size()) + ev_->num_constraints(); }

  bool operator()(double const* const* parameters, double* residuals) const {
    if (ev_->Exhausted()) return false;  // Ceres treats this as a failed step
    const std::vector<double> x(parameters[0], parameters[0] + ev_->dimension());
    const Evaluation& e = ev_->Evaluate(x, /*cheap_ok=*/false);
    if (e.terms.size() != scale_.size()) return false;
    int k = 0;
    for (size_t t = 0; t < scale_.size(); ++t) residuals[k++] = e.terms[t] / scale_[t];
    for (double c : e.constraints) residuals[k++] = kPenalty * std::max(0.0, c);
    return std::all_of(residuals, residuals + k, [](double r) { return std::isfinite(r); });
  }

 private:
  Evaluator* ev_;
  std::vector<double> scale_;
};

}  // namespace

int CeresStageBudget(int max_iterations, int m) {
  return 1 + max_iterations * (1 + kLineSearchTrials) * (2 * m + 1);
}

StageReport RunCeresStage(Evaluator& ev, std::vector<double>& x, int max_iterations) {
  // Ceres reports through glog; its failures are in the stage's termination
  // message, so keep glog quiet below FATAL.
  FLAGS_minloglevel = google::GLOG_FATAL;
  const StageScope scope(ev);
  StageReport r;
  r.name = "ceres";
  r.algorithm = "Levenberg-Marquardt (DENSE_QR, central numeric derivatives, bounds [0, 1])";

  std::vector<double> params = x;
  const Evaluation start = ev.Evaluate(x, false);
  ceres::NumericDiffOptions diff;
  diff.relative_step_size = 1e-2;  // settle times are resolved to one step: differentiate coarsely
  auto* functor = new Residuals(&ev, start);
  auto* cost = new ceres::DynamicNumericDiffCostFunction<Residuals, ceres::CENTRAL>(
      functor, ceres::TAKE_OWNERSHIP, diff);
  cost->AddParameterBlock(static_cast<int>(params.size()));
  cost->SetNumResiduals(functor->size());
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, params.data());
  for (int i = 0; i < static_cast<int>(params.size()); ++i) {
    problem.SetParameterLowerBound(params.data(), i, 0.0);
    problem.SetParameterUpperBound(params.data(), i, 1.0);
  }
  ceres::Solver::Options options;
  options.max_num_iterations = max_iterations;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;
  // With bounds, Ceres line-searches along the projected step, and each
  // trial of that search costs a full Jacobian (2m + 1 simulated candidates);
  // by default up to 20 trials. Two keep the search's gain (1 kHz paper task:
  // the same objective, 900 against 1397 without it) at a fraction of the cost.
  options.max_num_line_search_step_size_iterations = kLineSearchTrials;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  r.termination = std::string(ceres::TerminationTypeToString(summary.termination_type)) +
                  (summary.message.empty() ? "" : ": " + summary.message);
  if (summary.termination_type != ceres::FAILURE && !ev.Exhausted()) ev.Evaluate(params, false);

  scope.Finish(r, x);
  return r;
}

}  // namespace tsm
