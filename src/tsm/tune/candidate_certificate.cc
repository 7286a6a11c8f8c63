#include "tsm/tune/candidate_certificate.h"

#include <limits>
#include <string>

#include "tsm/common/error.h"
#include "tsm/common/format.h"
#include "tsm/design/robustness_bounds.h"
#include "tsm/sim/measurement_bounds.h"

namespace tsm {

std::optional<ArmCertificate> CertifyCandidate(const TuningProblem& problem, const Gains& gains,
                                               const SimulationOptions& implementation, int cells,
                                               bool refine_coupling) {
  if (implementation.implementation != Implementation::kSampled) return std::nullopt;
  const int n = problem.dof();
  const SampledErrorBounds errors = ErrorBoundsOf(implementation, n);
  if (!errors.reason.empty()) {
    ArmCertificate none;
    none.reason = errors.reason;
    return none;
  }
  ArmCertificateInput in;
  in.nominal = problem.nominal;
  in.reference = problem.reference;
  in.horizon = implementation.horizon;
  in.law = problem.law->factory(gains.law_gains);
  in.beta = gains.beta;
  in.gamma = gains.gamma;
  in.d_bar = problem.d_bar;
  in.region_radius = problem.region_radius;
  if (problem.torque_limit.active()) in.torque_limit = problem.torque_limit.limit();
  in.period = errors.period;
  in.measurement = errors.measurement;
  in.torque_rate_limit = implementation.hardware.torque_rate_limit;
  if (problem.HasAnalyticBounds()) {
    std::vector<RobustnessBounds> bounds;
    for (int j = 0; j < n; ++j) {
      bounds.push_back(ComputeRobustnessBounds(
          {problem.d_bar(j), gains.Get("k1")(j), gains.Get("k2")(j), gains.Get("rho")(j),
           gains.beta(j), gains.gamma(j), problem.eta1(j), problem.eta2(j), problem.eta3(j)}));
    }
    StartFromContinuousBounds(bounds, in);
  }
  CertificateOptions options;
  options.cells = cells;
  options.refine_coupling = refine_coupling;
  options.pool = problem.pool.get();  // from inside one of its jobs this runs on the caller
  return CertifyArm(in, options);
}

std::vector<double> CertifiedConstraints(const ArmCertificate& c, const AccuracySpecs& specs,
                                         int dof) {
  if (!c.certified()) {
    // A command that may clip, or move faster than the torque-rate limit:
    // violated by more the more it asks beyond the limits, so that a search
    // sees which way gains with a certificate lie; else without limit.
    double v = std::numeric_limits<double>::infinity();
    if (c.rate_over_limit > 1.0)  // the sets hold; the limiter may act on them
      v = c.rate_over_limit;
    else if (c.clipped.size() && c.clipped.maxCoeff() > 0.0)
      v = 1.0 + (c.clipped.array() / c.d_bar.array()).maxCoeff();
    return std::vector<double>(2 * dof, v);
  }
  std::vector<double> out;
  for (int j = 0; j < dof; ++j) {
    out.push_back(c.joints[j].q_error / specs.q_error(j) - 1.0);
    out.push_back(c.joints[j].qdot_error / specs.qdot_error(j) - 1.0);
  }
  return out;
}

bool MeetsSpecs(const ArmCertificate& c, const AccuracySpecs& specs) {
  return Shortfall(c, specs).empty();
}

std::string Shortfall(const ArmCertificate& c, const AccuracySpecs& specs) {
  if (!c.certified()) return c.reason;
  for (size_t j = 0; j < c.joints.size(); ++j) {
    const int i = static_cast<int>(j);
    const std::string joint = "joint " + std::to_string(i + 1) + ": the certified ";
    if (!(c.joints[j].q_error <= specs.q_error(i)))
      return joint + "|q~| bound " + FormatShort(c.joints[j].q_error) + " rad is above the spec " +
             FormatShort(specs.q_error(i));
    if (!(c.joints[j].qdot_error <= specs.qdot_error(i)))
      return joint + "|q~dot| bound " + FormatShort(c.joints[j].qdot_error) +
             " rad/s is above the spec " + FormatShort(specs.qdot_error(i));
  }
  return "";
}

}  // namespace tsm
