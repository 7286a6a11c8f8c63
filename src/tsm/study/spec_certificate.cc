#include "tsm/study/spec_certificate.h"

#include "tsm/common/format.h"
#include "tsm/control/law_registry.h"
#include "tsm/sim/measurement_bounds.h"

namespace tsm {
namespace {

std::vector<std::string> Assumptions(const ProblemSpec& spec) {
  std::vector<std::string> out = {
      "d_bar bounds |M0^-1 (tau_d - F)| wherever the state goes (eq. 28)",
      "derivatives of the nominal dynamics and of q_d are taken on a grid along q_d(t), as "
      "d_bar is",
      "measurement noise stays within " + FormatValue(kNoiseSigmas) + " standard deviations",
      "the actuator applies the command, clipped at the plant's torque limit"};
  if (spec.simulation.hardware.velocity_estimate == VelocityEstimate::kLevant)
    out.push_back(
        "the levant differentiator's error set holds while |qddot| <= its lipschitz: checked on "
        "the set and along the entry's transient");
  if (spec.disturbance.region_radius.size())
    out.push_back("d_bar holds on |q - q_d| <= region_radius: the set is checked to lie inside");
  return out;
}

}  // namespace

SpecCertificate CertifySampled(const ProblemSpec& spec, const Analysis& analysis,
                               const SimulationOptions& sampled, const CertificateOptions& options,
                               bool entry) {
  SpecCertificate out;
  out.sample_rate_hz = sampled.sample_rate_hz;
  out.assumptions = Assumptions(spec);
  const SampledErrorBounds errors = ErrorBoundsOf(sampled, spec.dof);
  if (!errors.reason.empty()) {
    out.reason = errors.reason;
    return out;
  }
  ArmCertificateInput in;
  in.nominal = spec.nominal;
  in.reference = spec.reference;
  in.horizon = sampled.horizon;
  in.law = FindLaw(spec.controller.law)->factory(spec.controller.gains);
  in.beta = spec.controller.beta;
  in.gamma = spec.controller.gamma;
  in.period = errors.period;
  in.measurement = errors.measurement;
  in.torque_rate_limit = sampled.hardware.torque_rate_limit;
  in.region_radius = spec.disturbance.region_radius;
  if (spec.torque_limit.active()) in.torque_limit = spec.torque_limit.limit();
  in.d_bar.resize(spec.dof);
  std::vector<RobustnessBounds> bounds;
  for (int i = 0; i < spec.dof; ++i) {
    in.d_bar(i) = analysis.joints[i].design.d_bar;
    bounds.push_back(analysis.joints[i].bounds);
  }
  StartFromContinuousBounds(bounds, in);
  ThreadPool pool(ThreadCount(0));
  CertificateOptions parallel = options;
  if (!parallel.pool) parallel.pool = &pool;
  static_cast<ArmCertificate&>(out) = CertifyArm(in, parallel);
  if (entry && out.certified()) {
    const ReferenceSample start = spec.reference->Evaluate(0.0);
    EntryOptions within;
    within.max_time = sampled.horizon;
    within.pool = parallel.pool;
    out.entry = CertifyEntry(in, out, spec.q0 - start.q, spec.qdot0 - start.qdot, within);
    out.assumptions.push_back(
        "the entry time bounds the drift of the held torque along the transient to first order "
        "along q_d(t), as inside the set, where the errors are larger");
    if (sampled.hardware.DelayIn(errors.period) > 0.0)
      out.assumptions.push_back(
          "the delay's first samples, which apply no torque, move the error as the nominal "
          "model's unactuated acceleration at the corners of the transient's reach (plus the "
          "disturbance bound)");
  }
  return out;
}

}  // namespace tsm
