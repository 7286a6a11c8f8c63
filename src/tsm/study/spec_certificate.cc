#include "tsm/study/spec_certificate.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "tsm/common/format.h"
#include "tsm/control/law_registry.h"
#include "tsm/design/inverse_dynamics_drift.h"

namespace tsm {
namespace {

// Rounds of the fixed point between the joints' sets and the drift δ̄ that
// couples them (δ̄ grows with every joint's set).
constexpr int kDriftRounds = 8;
constexpr double kDriftGrowth = 1.05;  // a δ̄ that was too small is raised past the new value
constexpr double kDriftSettled = 0.02;

struct Setup {
  double period = 0.0, age = 0.0;
  std::vector<SampledMeasurement> measurement;
};

// The law's input errors from the encoder, the noise and the q̇ estimate.
std::string MeasurementOf(const ProblemSpec& spec, const SimulationOptions& sampled,
                          const InverseDynamicsDrift& drift, Setup& setup) {
  const ControllerHardwareOptions& hw = sampled.hardware;
  const double t = 1.0 / sampled.sample_rate_hz;
  setup.period = t;
  setup.age = std::ceil(hw.DelayIn(t) - 1e-9) * t;
  if (hw.velocity_estimate == VelocityEstimate::kLevant)
    return "the levant velocity estimate has no error bound the certificate can use";
  if (hw.torque_rate_limit.size() != 0)
    return "a torque-rate limit is not covered: the certificate takes every command as applied";
  for (int i = 0; i < spec.dof; ++i) {
    SampledMeasurement m;
    const double quantization = hw.quantization.size() ? hw.quantization(i) : 0.0;
    const double sigma_q = sampled.noise_sigma_q.size() ? sampled.noise_sigma_q(i) : 0.0;
    const double sigma_v = sampled.noise_sigma_qdot.size() ? sampled.noise_sigma_qdot(i) : 0.0;
    m.e_error = 0.5 * quantization + kNoiseSigmas * sigma_q;
    m.age = setup.age;
    m.qddot_ref = drift.reference_acceleration()(i);
    switch (hw.velocity_estimate) {
      case VelocityEstimate::kMeasured:
        m.edot_error = kNoiseSigmas * sigma_v;
        break;
      case VelocityEstimate::kBackwardDifference:
        m.edot_error = 2.0 * m.e_error / t;
        m.velocity_lag = 0.5 * t;
        break;
      case VelocityEstimate::kFirstOrder: {  // weights α(1−α)^j on differences j samples old
        const double alpha = 1.0 - std::exp(-2.0 * M_PI * hw.cutoff_hz * t);
        m.edot_error = 2.0 * m.e_error / t;
        m.velocity_lag = t * ((1.0 - alpha) / alpha + 0.5);
        break;
      }
      case VelocityEstimate::kLevant:
        break;
    }
    setup.measurement.push_back(m);
  }
  return "";
}

// What the joints' sets add to d̄: the drift δ̄ of the held torque (q and
// q̇ move away from the law's input, an input `age` old acting until the end
// of the sample) and the acceleration of the torque the actuator clips.
struct Extra {
  Vec drift, clipped;
  Vec Total() const { return drift + clipped; }
};

Extra ExtraOf(const ProblemSpec& spec, const InverseDynamicsDrift& drift, const Setup& s,
              const std::vector<JointCertificate>& joints) {
  const int n = static_cast<int>(joints.size());
  Vec dq(n), dqdot(n), command(n), reach_q(n), reach_qdot(n);
  const double span = s.age + s.period;
  for (int i = 0; i < n; ++i) {
    const JointCertificate& c = joints[i];
    const SampledMeasurement& m = s.measurement[i];
    // once in S: |q̃̇| <= its bound (plus a sample's change), |ë| <= sup|u| on S + w̄
    const double accel = c.command_on_set + c.accel - c.command;
    const double edot = c.qdot_error + s.period * accel;
    dq(i) = m.e_error + span * (drift.reference_velocity()(i) + edot);
    dqdot(i) = m.edot_error + m.velocity_lag * (accel + m.qddot_ref) +
               span * (drift.reference_acceleration()(i) + accel);
    command(i) = c.command_on_set;
    reach_q(i) = c.q_error + dq(i);
    reach_qdot(i) = c.qdot_error + dqdot(i);
  }
  Extra out{drift.Bound(dq, dqdot, command), Vec::Zero(n)};
  if (spec.torque_limit.active()) {
    out.clipped = drift.ClippedBound(reach_q, reach_qdot, command, spec.torque_limit.limit());
  }
  return out;
}

// Why the sets did not settle when the torque limit clips the command.
constexpr const char* kClippedReason =
    "the torque limit may clip the law's command inside the set, and the clipped torque, taken "
    "as a disturbance, grows the sets without bound (the bound on the command aligns every "
    "joint's worst case)";

std::vector<std::string> Assumptions(const ProblemSpec& spec) {
  std::vector<std::string> out = {
      "d_bar bounds |M0^-1 (tau_d - F)| wherever the state goes (eq. 28)",
      "derivatives of the nominal dynamics and of q_d are taken on a grid along q_d(t), as "
      "d_bar is",
      "measurement noise stays within " + FormatValue(kNoiseSigmas) + " standard deviations",
      "the actuator applies the command, clipped at the plant's torque limit"};
  if (spec.disturbance.region_radius.size())
    out.push_back("d_bar holds on |q - q_d| <= region_radius: the set is checked to lie inside");
  return out;
}

}  // namespace

SpecCertificate CertifySampled(const ProblemSpec& spec, const Analysis& analysis,
                               const SimulationOptions& sampled,
                               const CertificateOptions& options) {
  SpecCertificate out;
  out.sample_rate_hz = sampled.sample_rate_hz;
  out.assumptions = Assumptions(spec);
  const int n = spec.dof;
  const InverseDynamicsDrift drift(*spec.nominal, *spec.reference, sampled.horizon);
  Setup setup;
  out.reason = MeasurementOf(spec, sampled, drift, setup);
  if (!out.reason.empty()) return out;
  const auto law = FindLaw(spec.controller.law)->factory(spec.controller.gains);
  out.d_bar.resize(n);
  for (int i = 0; i < n; ++i) out.d_bar(i) = analysis.joints[i].design.d_bar;
  out.reference_term = (setup.age + setup.period) * drift.reference_jerk();
  Vec extra_used = Vec::Zero(n), clipped = Vec::Zero(n);
  bool valid = false;
  for (int round = 0; round < kDriftRounds; ++round) {
    std::vector<JointCertificate> joints;
    for (int i = 0; i < n; ++i) {
      const RobustnessBounds& b = analysis.joints[i].bounds;
      const SampledMeasurement& m = setup.measurement[i];
      const SampledErrorMap map(setup.period, spec.controller.beta(i), spec.controller.gamma(i),
                                law, i, out.d_bar(i) + extra_used(i) + out.reference_term(i));
      joints.push_back(CertifyJoint(map, m, 2.0 * b.q_error_bound_tight + 10.0 * m.e_error + 1e-9,
                                    2.0 * b.qdot_error_bound_tight + 10.0 * m.edot_error + 1e-9,
                                    options));
      if (joints.back().certified) continue;
      if (!valid) {
        out.joints = joints;
        out.reason = "joint " + std::to_string(i + 1) + ": " + joints.back().reason;
        if (clipped.maxCoeff() > 0.0) out.reason = kClippedReason;
      }
      break;
    }
    if (joints.size() < static_cast<size_t>(n)) break;  // a joint failed: keep the last valid
    const Extra extra = ExtraOf(spec, drift, setup, joints);
    clipped = extra.clipped;
    const Vec needed = extra.Total();
    if ((needed.array() <= extra_used.array()).all()) {  // the sets hold with what they used
      const bool settled = valid && (extra_used - needed).maxCoeff() <=
                                        kDriftSettled * (out.d_bar + extra_used).minCoeff();
      out.joints = joints;
      // The sets were computed with extra_used >= needed: the excess is drift.
      out.drift = extra.drift + (extra_used - needed);
      out.clipped = extra.clipped;
      valid = true;
      if (settled) break;
      extra_used = needed;
    } else {
      extra_used = extra_used.cwiseMax(kDriftGrowth * needed);
    }
  }
  if (!valid) {
    if (out.reason.empty()) out.reason = "the drift of the held torque inside a sample did not settle";
    return out;
  }
  out.reason.clear();
  out.w_bar = out.d_bar + out.drift + out.clipped + out.reference_term;
  const Vec& radius = spec.disturbance.region_radius;
  for (int i = 0; i < radius.size(); ++i) {
    if (out.joints[i].q_error <= radius(i)) continue;
    out.reason = "joint " + std::to_string(i + 1) + ": the set reaches |q~| = " +
                 FormatValue(out.joints[i].q_error) + " rad, beyond region_radius " +
                 FormatValue(radius(i)) + " rad, where d_bar was computed";
    return out;
  }
  return out;
}

}  // namespace tsm
