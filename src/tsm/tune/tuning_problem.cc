#include "tsm/tune/tuning_problem.h"

#include <algorithm>
#include <cmath>

#include "tsm/common/bit_equal.h"
#include "tsm/control/tsm_controller.h"
#include "tsm/design/robustness_bounds.h"
#include "tsm/sim/closed_loop.h"
#include "tsm/sim/simulator.h"
#include "tsm/tune/candidate_certificate.h"
#include "tsm/tune/candidate_cutoff.h"

namespace tsm {
namespace {

// Constraint value of a settle time against the deadline: unheld counts as
// twice the horizon.
double SettleConstraint(const std::optional<double>& t, double deadline, double horizon) {
  return t.value_or(2.0 * horizon) / deadline - 1.0;
}

// For each scenario, the index of the first scenario with the same run.
std::vector<size_t> FirstSameRun(const std::vector<Scenario>& scenarios) {
  std::vector<size_t> first(scenarios.size());
  for (size_t i = 0; i < scenarios.size(); ++i) {
    first[i] = i;
    for (size_t k = 0; k < i; ++k) {
      if (first[k] == k && scenarios[i].SameRunAs(scenarios[k])) {
        first[i] = k;
        break;
      }
    }
  }
  return first;
}

}  // namespace

bool Scenario::SameRunAs(const Scenario& other) const {
  return plant == other.plant && BitEqual(q0, other.q0) && BitEqual(qdot0, other.qdot0) &&
         disturbance.SameAs(other.disturbance);
}

int TuningProblem::NumConstraints() const {
  int per_joint = UsesContinuousBounds() ? 4 : 2;  // eq. (42), eq. (41), settle q, settle qdot
  if (specs.peak_torque_limit) ++per_joint;
  if (specs.chattering_budget) ++per_joint;
  if (require_certificate) per_joint += 2;  // the certified |q~| and |q~dot| bounds
  return per_joint * dof();
}

std::vector<double> TuningProblem::AnalyticConstraints(const Gains& g) const {
  std::vector<double> c;
  if (!UsesContinuousBounds()) return c;
  const Vec &k1 = g.Get("k1"), &k2 = g.Get("k2"), &rho = g.Get("rho");
  for (int j = 0; j < dof(); ++j) {
    const JointDesign d{d_bar(j),   k1(j),   k2(j),   rho(j), g.beta(j),
                        g.gamma(j), eta1(j), eta2(j), eta3(j)};
    const RobustnessBounds b = ComputeRobustnessBounds(d);
    c.push_back(b.q_error_bound / specs.q_error(j) - 1.0);        // eq. (42)
    c.push_back(b.qdot_error_bound / specs.qdot_error(j) - 1.0);  // eq. (41)
  }
  return c;
}

Evaluation TuningProblem::Evaluate(const Gains& gains, const SimulationOptions* options,
                                   const Cutoff* cutoff) const {
  const SimulationOptions& opt = options ? *options : simulation;
  Evaluation e;
  e.gains = gains;
  const std::vector<double> analytic = AnalyticConstraints(gains);
  e.analytic_ok = std::all_of(analytic.begin(), analytic.end(), [](double v) { return v <= 0.0; });

  auto controller = std::make_shared<const TsmController>(
      nominal, SlidingSurface(gains.beta, gains.gamma), law->factory(gains.law_gains));
  const MetricThresholds thresholds{specs.q_error, specs.qdot_error, Vec::Constant(dof(), 1e-6),
                                    final_window, hf_cutoff_hz};
  e.scenarios.resize(scenarios.size());
  auto run = [&](size_t i) {
    const Scenario& sc = scenarios[i];
    ClosedLoop loop{sc.plant, torque_limit, reference, controller, sc.disturbance, sc.q0, sc.qdot0};
    MetricsAccumulator metrics(thresholds, torque_limit, opt.horizon);
    std::optional<CandidateCutoff> stop;
    std::vector<Observer*> observers{&metrics};
    if (cutoff) observers.push_back(&stop.emplace(metrics, *this, opt.horizon, *cutoff));
    const SimulationResult r = Simulate(loop, opt, observers);
    const bool stopped = r.status == SimulationStatus::kStopped;
    e.scenarios[i] = {sc.name,
                      r.ok(),
                      stopped,
                      ToString(r.status),
                      stopped ? metrics.AtLeast() : metrics.Finish(r.ok()),
                      false};
  };
  // A scenario whose run equals an earlier one's takes that one's outcome.
  const std::vector<size_t> first = FirstSameRun(scenarios);
  std::vector<size_t> distinct;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    if (first[i] == i) distinct.push_back(i);
  }
  auto run_distinct = [&](std::size_t k) { run(distinct[k]); };
  if (pool) {
    pool->ForEach(distinct.size(), run_distinct);
  } else {
    for (std::size_t k = 0; k < distinct.size(); ++k) run_distinct(k);
  }
  for (size_t i = 0; i < scenarios.size(); ++i) {
    if (first[i] == i) continue;
    e.scenarios[i] = e.scenarios[first[i]];
    e.scenarios[i].scenario = scenarios[i].name;
  }
  e.simulated = true;

  // Constraints, joint by joint, worst scenario. The certificate is not
  // computed for a candidate whose runs were cut off (it cannot be feasible).
  const int n = dof();
  std::vector<double> certified(2 * n, -1.0);
  if (require_certificate && !std::any_of(e.scenarios.begin(), e.scenarios.end(),
                                          [](const ScenarioOutcome& s) { return s.stopped; })) {
    if (const auto c = CertifyCandidate(*this, gains, opt, certificate_cells)) {
      certified = CertifiedConstraints(*c, specs, n);
      e.certificate_reason = c->reason;
    }
  }
  const double deadline = specs.settle_deadline.value_or(0.0);
  for (int j = 0; j < n; ++j) {
    double c_q = -1.0, c_qd = -1.0, c_peak = -1.0, c_chat = -1.0;
    for (ScenarioOutcome& s : e.scenarios) {
      const JointMetrics& m = s.joints[j];
      const double fail = s.ok || s.stopped ? 0.0 : 1.0;  // a failed run violates everything
      if (specs.settle_deadline) {
        c_q = std::max(c_q, SettleConstraint(m.settle_time_q, deadline, opt.horizon) + fail);
        c_qd = std::max(c_qd, SettleConstraint(m.settle_time_qdot, deadline, opt.horizon) + fail);
      } else {
        c_q = std::max(c_q, m.final_abs_q_error / specs.q_error(j) - 1.0 + fail);
        c_qd = std::max(c_qd, m.final_abs_qdot_error / specs.qdot_error(j) - 1.0 + fail);
      }
      if (specs.peak_torque_limit) {
        c_peak = std::max(c_peak, m.peak_torque / (*specs.peak_torque_limit)(j)-1.0 + fail);
      }
      if (specs.chattering_budget) {
        c_chat = std::max(c_chat, m.chattering_index / *specs.chattering_budget - 1.0 + fail);
      }
    }
    const std::string idx = "[" + std::to_string(j) + "]";
    if (UsesContinuousBounds()) {
      e.constraints.push_back(analytic[2 * j]);
      e.constraint_names.push_back("q_error_bound" + idx);
      e.constraints.push_back(analytic[2 * j + 1]);
      e.constraint_names.push_back("qdot_error_bound" + idx);
    }
    e.constraints.push_back(c_q);
    e.constraint_names.push_back((specs.settle_deadline ? "settle_time_q" : "final_abs_q_error") +
                                 idx);
    e.constraints.push_back(c_qd);
    e.constraint_names.push_back(
        (specs.settle_deadline ? "settle_time_qdot" : "final_abs_qdot_error") + idx);
    if (specs.peak_torque_limit) {
      e.constraints.push_back(c_peak);
      e.constraint_names.push_back("peak_torque" + idx);
    }
    if (specs.chattering_budget) {
      e.constraints.push_back(c_chat);
      e.constraint_names.push_back("chattering_index" + idx);
    }
    if (require_certificate) {
      e.constraints.push_back(certified[2 * j]);
      e.constraint_names.push_back("certified_q_error" + idx);
      e.constraints.push_back(certified[2 * j + 1]);
      e.constraint_names.push_back("certified_qdot_error" + idx);
    }
  }
  std::vector<JointMetrics> all;
  for (const ScenarioOutcome& s : e.scenarios) {
    all.insert(all.end(), s.joints.begin(), s.joints.end());
    e.cut_off = e.cut_off || s.stopped;
  }
  e.objective = WeightedObjective(weights, all, opt.horizon);
  e.objective_parts = ObjectiveParts(weights, all, opt.horizon);
  e.feasible = !e.cut_off && std::all_of(e.constraints.begin(), e.constraints.end(), [](double v) {
    return v <= 0.0 && std::isfinite(v);
  }) && std::isfinite(e.objective);
  for (ScenarioOutcome& s : e.scenarios) {
    s.meets_specs = s.ok;
    for (int j = 0; j < n && s.meets_specs; ++j) s.meets_specs = specs.JointMeets(s.joints[j], j);
  }
  return e;
}

}  // namespace tsm
