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
constexpr int kTorqueInstants = 500;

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

// δ̄ from the joints' sets: how far q and q̇ move from the law's input while
// its torque is held (an input `age` old acts until the end of the sample).
Vec DriftOf(const InverseDynamicsDrift& drift, const Setup& s,
            const std::vector<JointCertificate>& joints) {
  const int n = static_cast<int>(joints.size());
  Vec dq(n), dqdot(n), command(n);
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
  }
  return drift.Bound(dq, dqdot, command);
}

// The first joint whose set needs more torque than the plant's limit.
std::string CheckSaturation(const ProblemSpec& spec, const SpecCertificate& c, double horizon) {
  if (!spec.torque_limit.active()) return "";
  const auto data = spec.nominal->CreateData();
  Vec command(spec.dof);
  for (int i = 0; i < spec.dof; ++i) command(i) = c.joints[i].command_on_set;
  for (int k = 0; k <= kTorqueInstants; ++k) {
    const ReferenceSample r = spec.reference->Evaluate(horizon * k / kTorqueInstants);
    const Vec tau = spec.nominal->InverseDynamics(r.q, r.qdot, r.qddot, *data).cwiseAbs() +
                    spec.nominal->M(r.q, *data).cwiseAbs() * command;
    for (int i = 0; i < spec.dof; ++i) {
      if (!spec.torque_limit.Saturates(i, tau(i))) continue;
      return "joint " + std::to_string(i + 1) + ": the set may need " + FormatValue(tau(i)) +
             " N m, beyond the torque limit " + FormatValue(spec.torque_limit.limit()(i)) +
             " N m (the certificate takes every command as applied)";
    }
  }
  return "";
}

std::vector<std::string> Assumptions(const ProblemSpec& spec) {
  std::vector<std::string> out = {
      "d_bar bounds |M0^-1 (tau_d - F)| wherever the state goes (eq. 28)",
      "derivatives of the nominal dynamics and of q_d are taken on a grid along q_d(t), as "
      "d_bar is",
      "measurement noise stays within " + FormatValue(kNoiseSigmas) + " standard deviations",
      "the torque is applied as commanded (no saturation inside the set)"};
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
  Vec drift_used = Vec::Zero(n);
  bool valid = false;
  for (int round = 0; round < kDriftRounds; ++round) {
    std::vector<JointCertificate> joints;
    for (int i = 0; i < n; ++i) {
      const RobustnessBounds& b = analysis.joints[i].bounds;
      const SampledMeasurement& m = setup.measurement[i];
      const SampledErrorMap map(setup.period, spec.controller.beta(i), spec.controller.gamma(i),
                                law, i, out.d_bar(i) + drift_used(i) + out.reference_term(i));
      joints.push_back(CertifyJoint(map, m, 2.0 * b.q_error_bound_tight + 10.0 * m.e_error + 1e-9,
                                    2.0 * b.qdot_error_bound_tight + 10.0 * m.edot_error + 1e-9,
                                    options));
      if (joints.back().certified) continue;
      if (!valid) {
        out.joints = joints;
        out.reason = "joint " + std::to_string(i + 1) + ": " + joints.back().reason;
      }
      return out;
    }
    const Vec needed = DriftOf(drift, setup, joints);
    if ((needed.array() <= drift_used.array()).all()) {  // the sets hold with the δ̄ they used
      const bool settled = valid && (drift_used - needed).maxCoeff() <=
                                        kDriftSettled * (out.d_bar + drift_used).minCoeff();
      out.joints = joints;
      out.drift = drift_used;
      valid = true;
      if (settled) break;
      drift_used = needed;
    } else {
      drift_used = drift_used.cwiseMax(kDriftGrowth * needed);
    }
  }
  if (!valid) {
    out.reason = "the drift of the held torque inside a sample did not settle";
    return out;
  }
  out.w_bar = out.d_bar + out.drift + out.reference_term;
  out.reason = CheckSaturation(spec, out, sampled.horizon);
  if (!out.reason.empty()) return out;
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
