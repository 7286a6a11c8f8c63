#include "tsm/tune/ceres_stage.h"

#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace tsm {
namespace {

constexpr double kPenalty = 100.0;

// Residuals of one candidate: sqrt(w)·term/scale for each weighted objective
// term, joint and scenario, then kPenalty·max(0, c) for each constraint.
class Residuals {
 public:
  Residuals(Evaluator* ev, const Evaluation& start) : ev_(ev) {
    const ObjectiveWeights& w = ev->problem().weights;
    terms_ = {{w.peak_torque, 0}, {w.rms_torque, 1}, {w.settle_time, 2}, {w.chattering, 3}};
    for (const auto& [weight, which] : terms_)
      scale_.push_back(std::max(1e-9, Aggregate(start, which)));
  }

  int size() const { return static_cast<int>(terms_.size()) + ev_->problem().NumConstraints(); }

  bool operator()(double const* const* parameters, double* residuals) const {
    const int m = ev_->param().size();
    const std::vector<double> x(parameters[0], parameters[0] + m);
    if (ev_->Exhausted()) return false;  // Ceres treats this as a failed step
    const Evaluation& e = ev_->Evaluate(x, /*skip_infeasible_analytic=*/false);
    int k = 0;
    for (size_t t = 0; t < terms_.size(); ++t) {
      residuals[k++] = std::sqrt(terms_[t].first) * Aggregate(e, terms_[t].second) / scale_[t];
    }
    for (double c : e.constraints) residuals[k++] = kPenalty * std::max(0.0, c);
    for (int i = 0; i < k; ++i) {
      if (!std::isfinite(residuals[i])) return false;
    }
    return true;
  }

 private:
  static double Metric(const JointMetrics& m, int which, double horizon) {
    switch (which) {
      case 0:
        return m.peak_torque;
      case 1:
        return m.rms_torque;
      case 2:
        return std::max(m.settle_time_q.value_or(horizon), m.settle_time_qdot.value_or(horizon));
      default:
        return m.chattering_index;
    }
  }
  // A smooth stand-in for the max over scenarios and joints: the root mean
  // square, which keeps every scenario in the gradient.
  double Aggregate(const Evaluation& e, int which) const {
    double sum = 0.0;
    int count = 0;
    for (const ScenarioOutcome& s : e.scenarios) {
      for (const JointMetrics& m : s.joints) {
        const double v = Metric(m, which, ev_->problem().simulation.horizon);
        sum += v * v;
        ++count;
      }
    }
    return count ? std::sqrt(sum / count) : 0.0;
  }

  Evaluator* ev_;
  std::vector<std::pair<double, int>> terms_;
  std::vector<double> scale_;
};

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

CeresStageResult RunCeresStage(Evaluator& ev, std::vector<double>& x, int max_iterations) {
  const auto t0 = std::chrono::steady_clock::now();
  CeresStageResult out;
  StageReport& r = out.report;
  r.name = "ceres";
  r.algorithm = "trust-region Levenberg-Marquardt, DENSE_QR, central numeric derivatives";
  const int start_count = ev.evaluations();
  const double best_before = ev.best().empty() ? 0.0 : ev.best().front().second.objective;
  const bool had_best = !ev.best().empty();
  const Gains before = ev.param().ToGains(x);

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
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  r.termination = summary.message.empty()
                      ? ceres::TerminationTypeToString(summary.termination_type)
                      : std::string(ceres::TerminationTypeToString(summary.termination_type)) +
                            ": " + summary.message;
  if (summary.termination_type != ceres::FAILURE && !ev.Exhausted()) ev.Evaluate(params, false);

  r.evaluations = ev.evaluations() - start_count;
  r.found_feasible = !ev.best().empty();
  if (r.found_feasible) {
    r.objective = ev.best().front().second.objective;
    r.improved = !had_best || r.objective < best_before;
  }
  if (r.improved) {
    x = ev.best().front().first;
    const Gains after = ev.param().ToGains(x);
    const char* names[] = {"k1", "k2", "rho", "beta", "gamma"};
    const Vec* b[] = {&before.k1, &before.k2, &before.rho, &before.beta, &before.gamma};
    const Vec* a[] = {&after.k1, &after.k2, &after.rho, &after.beta, &after.gamma};
    for (int p = 0; p < 5; ++p) {
      for (int j = 0; j < a[p]->size(); ++j) {
        if (Fmt((*a[p])(j)) != Fmt((*b[p])(j))) {
          out.changes.push_back(std::string(names[p]) + "[" + std::to_string(j) +
                                "]: " + Fmt((*b[p])(j)) + " -> " + Fmt((*a[p])(j)));
        }
      }
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace tsm
