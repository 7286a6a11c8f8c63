#include "tsm/design/analysis.h"

#include "tsm/common/error.h"
#include "tsm/control/sliding_surface.h"
#include "tsm/design/settling_time.h"

namespace tsm {

namespace {

JointDesign JointDesignOf(const DesignInput& in, int i) {
  return {in.d_bar(i), in.k1(i),   in.k2(i),   in.rho(i), in.beta(i),
          in.gamma(i), in.eta1(i), in.eta2(i), in.eta3(i)};
}

}  // namespace

Analysis Analyze(const DesignInput& in) {
  // Every joint first, so that the surface below is valid.
  for (int i = 0; i < in.dof(); ++i) ValidateJointDesign(JointDesignOf(in, i), i);
  const Vec s0 = SlidingSurface(in.beta, in.gamma).s(in.e0, in.edot0);
  Analysis a;
  for (int i = 0; i < in.dof(); ++i) {
    JointAnalysis j{};
    j.design = JointDesignOf(in, i);
    j.signal_bound = in.signal_bound(i);
    j.bounds = ComputeRobustnessBounds(j.design);
    j.inverse = ComputeInverseDesign(j.design, {in.q_error(i), in.qdot_error(i)}, i);
    j.reach_time_bound = ReachingTime(s0(i), j.design.k1, j.design.k2, j.design.rho);
    j.sliding_time_bound = SlidingTime(in.e0(i), j.design.beta, j.design.gamma);
    j.meets_q_error = j.bounds.q_error_bound <= in.q_error(i);
    j.meets_qdot_error = j.bounds.qdot_error_bound <= in.qdot_error(i);
    if (in.declared_acceleration_bound &&
        in.signal_bound(i) > (*in.declared_acceleration_bound)(i) * (1.0 + 1e-12)) {
      a.warnings.push_back("joint " + std::to_string(i + 1) +
                           ": the disturbance signals may reach " +
                           FormatValue(in.signal_bound(i)) + " > declared bound " +
                           FormatValue((*in.declared_acceleration_bound)(i)) +
                           "; the analytic guarantee assumes the declared bound");
    }
    a.joints.push_back(j);
  }
  if (in.unmodelled_model_error) {
    a.warnings.push_back(
        "nominal model differs from the plant: the model error F adds to the "
        "acceleration-level disturbance; the declared bound must include it");
  }
  return a;
}

}  // namespace tsm
