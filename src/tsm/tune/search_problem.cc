#include "tsm/tune/search_problem.h"

#include "tsm/reference/tabulated_reference.h"
#include "tsm/sim/simulator.h"

namespace tsm {

TuningProblem SearchProblem(const TuningProblem& problem) {
  TuningProblem search = problem;
  AccuracySpecs& specs = search.specs;
  if (specs.settle_deadline) *specs.settle_deadline *= 1.0 - kSearchMargin;
  if (specs.peak_torque_limit) {
    // Not where the actuator saturates at or below the limit: a clamped
    // torque meets it exactly, and a tighter limit would reject every run.
    Vec& peak = *specs.peak_torque_limit;
    const TorqueLimit& actuator = problem.torque_limit;
    for (Eigen::Index j = 0; j < peak.size(); ++j) {
      if (!(actuator.active() && actuator.limit()(j) <= peak(j))) peak(j) *= 1.0 - kSearchMargin;
    }
  }
  if (specs.chattering_budget) *specs.chattering_budget *= 1.0 - kSearchMargin;
  const TimeGrid grid = ReferenceInstants(problem.simulation);
  if (!grid.instants.empty()) {
    search.reference =
        std::make_shared<const TabulatedReference>(problem.reference, grid.instants, grid.spacing);
  }
  return search;
}

Parameterization MakeParameterization(const TuningProblem& problem, const TuningOptions& o,
                                      const SearchBox& box) {
  if (!o.bound_coordinates || !problem.UsesContinuousBounds()) {
    return Parameterization(*problem.law, box, problem.dof(), o.shared_gains);
  }
  std::vector<JointBoundData> bounds;
  for (int j = 0; j < problem.dof(); ++j) {
    bounds.push_back({problem.d_bar(j), problem.eta1(j), problem.eta2(j), problem.eta3(j),
                      problem.specs.q_error(j), problem.specs.qdot_error(j)});
  }
  return Parameterization(*problem.law, box, problem.dof(), o.shared_gains, std::move(bounds));
}

}  // namespace tsm
