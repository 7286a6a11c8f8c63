#include "tsm/design/arm_certificate.h"

#include <algorithm>
#include <string>

#include "tsm/common/error.h"
#include "tsm/common/format.h"
#include "tsm/design/coupling_extra.h"

namespace tsm {
namespace {

// Rounds of the fixed point between the joints' sets and the w̄ they need.
constexpr int kRounds = 8;
constexpr double kGrowth = 1.05;   // a w̄ that was too small is raised past what was needed
constexpr double kSettled = 0.02;  // of the smallest d̄ + extra: stop refining
// The first round's drift and clipped torque, a fraction of d̄: typically
// above what the sets need (a round that holds at once), rarely far above.
constexpr double kFirstExtra = 0.02;
constexpr double kFirstHalfWidthE = 1e-3, kFirstHalfWidthEdot = 1e-2;

constexpr const char* kClippedReason =
    "the torque limit may clip the law's command inside the set, and the clipped torque, taken "
    "as a disturbance, grows the sets without bound (the bound on the command aligns every "
    "joint's worst case)";

std::vector<JointReach> ReachOf(const std::vector<JointCertificate>& joints) {
  std::vector<JointReach> out;
  for (const JointCertificate& c : joints)
    out.push_back({c.q_error, c.qdot_error, c.command_on_set, c.accel - c.command, c.command_step});
  return out;
}

void Validate(const ArmCertificateInput& in) {
  if (!in.nominal || !in.reference || !in.law)
    throw InvalidArgument("certificate", "needs a nominal model, a reference and a law");
  const int n = in.nominal->dof();
  RequireGreater("sample period", in.period, 0.0);
  auto size = [n](const char* name, long s, bool optional) {
    if (s == n || (optional && s == 0)) return;
    throw InvalidArgument(name,
                          std::to_string(s) + " entries for " + std::to_string(n) + " joints");
  };
  size("beta", in.beta.size(), false);
  size("gamma", in.gamma.size(), false);
  size("d_bar", in.d_bar.size(), false);
  size("measurement", static_cast<long>(in.measurement.size()), false);
  size("torque_limit", in.torque_limit.size(), true);
  size("region_radius", in.region_radius.size(), true);
  size("torque_rate_limit", in.torque_rate_limit.size(), true);
  size("e_half", in.e_half.size(), true);
  size("edot_half", in.edot_half.size(), true);
}

}  // namespace

std::string RateLimitReason(const Vec& command_rate, const Vec& rate_limit, const char* where) {
  for (int i = 0; i < rate_limit.size(); ++i) {
    if (command_rate(i) <= rate_limit(i)) continue;
    return "joint " + std::to_string(i + 1) + ": the command may move at " +
           FormatValue(command_rate(i)) + " N.m/s on the " + where +
           ", beyond the torque-rate limit of " + FormatValue(rate_limit(i)) +
           " N.m/s, which would then hold it back";
  }
  return "";
}

std::string LevantLimitReason(const std::vector<SampledMeasurement>& measurement, const Vec& qddot,
                              const char* where) {
  for (int i = 0; i < qddot.size(); ++i) {
    const auto& d = measurement[i].levant;
    if (!d || qddot(i) <= d->lipschitz) continue;
    return "joint " + std::to_string(i + 1) + ": |qddot| may reach " + FormatShort(qddot(i)) +
           " rad/s^2 on the " + where + ", beyond the levant differentiator's lipschitz " +
           FormatShort(d->lipschitz) + ", the bound its error set assumes";
  }
  return "";
}

void StartFromContinuousBounds(const std::vector<RobustnessBounds>& bounds,
                               ArmCertificateInput& in) {
  const int n = static_cast<int>(bounds.size());
  in.e_half.resize(n);
  in.edot_half.resize(n);
  for (int i = 0; i < n; ++i) {
    const SampledMeasurement& m = in.measurement.at(i);
    in.e_half(i) = 2.0 * bounds[i].q_error_bound_tight + 10.0 * m.e_error + 1e-9;
    in.edot_half(i) = 2.0 * bounds[i].qdot_error_bound_tight + 10.0 * m.edot_error + 1e-9;
  }
}

ArmCertificate CertifyArm(const ArmCertificateInput& given, const CertificateOptions& options) {
  Validate(given);
  ArmCertificateInput in = given;
  const int n = in.nominal->dof();
  const InverseDynamicsDrift drift(*in.nominal, *in.reference, in.horizon);
  ArmCertificate out;
  out.d_bar = in.d_bar;
  out.reference_term.resize(n);
  for (int i = 0; i < n; ++i) {
    in.measurement[i].qddot_ref = drift.reference_acceleration()(i);
    out.reference_term(i) = (in.measurement[i].age + in.period) * drift.reference_jerk()(i);
  }
  Vec extra_used = kFirstExtra * in.d_bar, clipped = Vec::Zero(n);
  Vec first_clipped;  // at the first sets: how far the command asks beyond the limits
  if (!in.e_half.size()) in.e_half = Vec::Constant(n, kFirstHalfWidthE);
  if (!in.edot_half.size()) in.edot_half = Vec::Constant(n, kFirstHalfWidthEdot);
  bool valid = false;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<JointCertificate> joints(n);
    auto certify = [&](std::size_t k) {
      const int i = static_cast<int>(k);
      const SampledErrorMap map(in.period, in.beta(i), in.gamma(i), in.law, i,
                                in.d_bar(i) + extra_used(i) + out.reference_term(i));
      joints[k] = CertifyJoint(map, in.measurement[i], in.e_half(i), in.edot_half(i), options);
    };
    ForEachOn(options.pool, n, certify);
    const auto failed = std::find_if(joints.begin(), joints.end(),
                                     [](const JointCertificate& c) { return !c.certified; });
    if (failed != joints.end()) {  // keep the last valid round, if any
      if (!valid) {
        out.joints = joints;  // the reason when nothing is clipped (else kClippedReason below)
        const SampledMeasurement& m = in.measurement[failed - joints.begin()];
        out.reason = "joint " + std::to_string(failed - joints.begin() + 1) + ": " + failed->reason;
        if (m.levant)  // what the law's input errors start from
          out.reason += " (the levant differentiator's estimate of qdot may be off by up to " +
                        FormatShort(m.edot_error) + " rad/s at the samples)";
      }
      break;
    }
    for (int i = 0; i < n; ++i) {  // the next round's w̄ differs little: start from these domains
      in.e_half(i) = upper(joints[i].domain.e);
      in.edot_half(i) = upper(joints[i].domain.edot);
    }
    const CouplingExtra extra =
        ExtraOf(drift, in.period, in.measurement, ReachOf(joints), in.torque_limit);
    clipped = extra.clipped;
    if (!first_clipped.size()) first_clipped = clipped;
    const Vec needed = extra.Total();
    if ((needed.array() <= extra_used.array()).all()) {  // the sets hold with what they used
      const bool settled = valid && (extra_used - needed).maxCoeff() <=
                                        kSettled * (out.d_bar + extra_used).minCoeff();
      out.joints = joints;
      // The sets were computed with extra_used >= needed: the excess counts as drift.
      out.drift = extra.drift + (extra_used - needed);
      out.clipped = extra.clipped;
      valid = true;
      if (settled || !options.refine_coupling) break;
      extra_used = needed;
    } else {
      extra_used = extra_used.cwiseMax(kGrowth * needed);
    }
  }
  if (!valid) {
    if (clipped.maxCoeff() > 0.0) {
      out.reason = kClippedReason;
      out.clipped = first_clipped;
    } else if (out.reason.empty()) {
      out.reason = "the drift of the held torque inside a sample did not settle";
    }
    return out;
  }
  out.reason.clear();
  out.w_bar = out.d_bar + out.drift + out.clipped + out.reference_term;
  auto command_step = [&](std::size_t k) {
    const int i = static_cast<int>(k);
    JointCertificate& c = out.joints[k];
    c.command_step = CommandStepOnSet(
        SampledErrorMap(in.period, in.beta(i), in.gamma(i), in.law, i, c.accel - c.command), c);
  };
  ForEachOn(options.pool, n, command_step);
  out.command_rate =
      CommandStepOf(drift, in.period, in.measurement, ReachOf(out.joints)) / in.period;
  if (in.torque_rate_limit.size())
    out.rate_over_limit = (out.command_rate.array() / in.torque_rate_limit.array()).maxCoeff();
  out.reason = RateLimitReason(out.command_rate, in.torque_rate_limit, "set");
  if (!out.reason.empty()) return out;
  Vec qddot(n);  // sup |q̈| on the set: |q̈_d| + |u| + w̄
  for (int i = 0; i < n; ++i) {
    const JointCertificate& c = out.joints[i];
    qddot(i) = in.measurement[i].qddot_ref + c.command_on_set + (c.accel - c.command);
  }
  out.reason = LevantLimitReason(in.measurement, qddot, "set");
  if (!out.reason.empty()) return out;
  for (int i = 0; i < in.region_radius.size(); ++i) {
    if (out.joints[i].q_error <= in.region_radius(i)) continue;
    out.reason = "joint " + std::to_string(i + 1) +
                 ": the set reaches |q~| = " + FormatValue(out.joints[i].q_error) +
                 " rad, beyond region_radius " + FormatValue(in.region_radius(i)) +
                 " rad, where d_bar was computed";
    break;
  }
  return out;
}

}  // namespace tsm
