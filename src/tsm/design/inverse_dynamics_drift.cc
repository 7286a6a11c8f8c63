#include "tsm/design/inverse_dynamics_drift.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace tsm {
namespace {

constexpr double kStep = 1e-6;      // central-difference step [rad], [rad/s]
constexpr double kJerkGrid = 1e-3;  // [s]

}  // namespace

InverseDynamicsDrift::InverseDynamicsDrift(const Manipulator& nominal, const Reference& reference,
                                           double horizon, int instants)
    : n_(nominal.dof()), spacing_(horizon / instants) {
  const auto data = nominal.CreateData();
  const int n = n_;
  for (int k = 0; k <= instants; ++k) {
    const ReferenceSample r = reference.Evaluate(horizon * k / instants);
    Instant in;
    const Mat m = nominal.M(r.q, *data);
    in.tau = nominal.InverseDynamics(r.q, r.qdot, r.qddot, *data).cwiseAbs();
    in.m = m.cwiseAbs();
    in.minv = m.inverse().cwiseAbs();
    in.dtau_dq.resize(n, n);
    in.dtau_dv.resize(n, n);
    in.dm_dq.resize(n, n * n);
    for (int l = 0; l < n; ++l) {
      Vec qp = r.q, qm = r.q, vp = r.qdot, vm = r.qdot;
      qp(l) += kStep;
      qm(l) -= kStep;
      vp(l) += kStep;
      vm(l) -= kStep;
      const double h2 = 2.0 * kStep;
      in.dtau_dq.col(l) = ((nominal.InverseDynamics(qp, r.qdot, r.qddot, *data) -
                            nominal.InverseDynamics(qm, r.qdot, r.qddot, *data)) /
                           h2)
                              .cwiseAbs();
      in.dtau_dv.col(l) = ((nominal.InverseDynamics(r.q, vp, r.qddot, *data) -
                            nominal.InverseDynamics(r.q, vm, r.qddot, *data)) /
                           h2)
                              .cwiseAbs();
      const Mat dm = ((nominal.M(qp, *data) - nominal.M(qm, *data)) / h2).cwiseAbs();
      for (int m = 0; m < n; ++m) in.dm_dq.col(l * n + m) = dm.col(m);
    }
    instants_.push_back(std::move(in));
  }
  jerk_ = qdot_max_ = qddot_max_ = Vec::Zero(n);
  const int steps = std::max(1, static_cast<int>(std::ceil(horizon / kJerkGrid)));
  ReferenceSample prev = reference.Evaluate(0.0);
  for (int k = 1; k <= steps; ++k) {
    const double h = horizon / steps;
    const ReferenceSample r = reference.Evaluate(h * k);
    jerk_ = jerk_.cwiseMax((r.qddot - prev.qddot).cwiseAbs() / h);
    qdot_max_ = qdot_max_.cwiseMax(r.qdot.cwiseAbs()).cwiseMax(prev.qdot.cwiseAbs());
    qddot_max_ = qddot_max_.cwiseMax(r.qddot.cwiseAbs()).cwiseMax(prev.qddot.cwiseAbs());
    prev = r;
  }
}

Vec InverseDynamicsDrift::TorqueChange(const Instant& in, const Vec& dq, const Vec& dqdot,
                                       const Vec& command) const {
  return in.dtau_dq * dq + in.dtau_dv * dqdot + MassChange(in, command, dq);
}

Vec InverseDynamicsDrift::MassChange(const Instant& in, const Vec& v, const Vec& dq) const {
  Vec torque = Vec::Zero(n_);
  for (int l = 0; l < n_; ++l) torque += (in.dm_dq.middleCols(l * n_, n_) * v * dq(l)).eval();
  return torque;
}

std::pair<size_t, size_t> InverseDynamicsDrift::Span(
    const std::optional<TimeWindow>& window) const {
  if (!window || !(spacing_ > 0.0)) return {0, instants_.size()};
  const double last = static_cast<double>(instants_.size() - 1);
  const double first = std::clamp(std::floor(window->t0 / spacing_), 0.0, last);
  const double end = std::clamp(std::ceil(window->t1 / spacing_), first, last);
  return {static_cast<size_t>(first), static_cast<size_t>(end) + 1};
}

template <class F>
Vec InverseDynamicsDrift::MaxOver(const std::optional<TimeWindow>& window, F at) const {
  Vec out = Vec::Zero(n_);
  const auto [first, end] = Span(window);
  for (size_t k = first; k < end; ++k) out = out.cwiseMax(at(instants_[k]));
  return out;
}

Vec InverseDynamicsDrift::Bound(const Vec& dq, const Vec& dqdot, const Vec& command,
                                const std::optional<TimeWindow>& window) const {
  return MaxOver(window, [&](const Instant& in) -> Vec {
    return in.minv * TorqueChange(in, dq, dqdot, command);
  });
}

Vec InverseDynamicsDrift::MostAt(const Instant& in, const Vec& reach_q, const Vec& reach_qdot,
                                 const Vec& command) const {
  return in.tau + in.m * command + TorqueChange(in, reach_q, reach_qdot, command);
}

Vec InverseDynamicsDrift::ClippedBound(const Vec& reach_q, const Vec& reach_qdot,
                                       const Vec& command, const Vec& limit,
                                       const std::optional<TimeWindow>& window) const {
  return MaxOver(window, [&](const Instant& in) -> Vec {
    return in.minv * (MostAt(in, reach_q, reach_qdot, command) - limit).cwiseMax(0.0);
  });
}

Vec InverseDynamicsDrift::LargestCommand(const Vec& reach_q, const Vec& reach_qdot,
                                         const Vec& command,
                                         const std::optional<TimeWindow>& window) const {
  return MaxOver(
      window, [&](const Instant& in) -> Vec { return MostAt(in, reach_q, reach_qdot, command); });
}

Vec InverseDynamicsDrift::CommandStep(const Vec& reach_q, const Vec& dq, const Vec& dqdot,
                                      const Vec& command, const Vec& command_step, double period,
                                      const std::optional<TimeWindow>& window) const {
  const Vec v_step = command_step + period * jerk_;
  return MaxOver(window, [&](const Instant& in) -> Vec {
    // |M0(q^m)| to first order along q_d, times the move of v = q̈_d + u
    return in.m * v_step + MassChange(in, v_step, reach_q) + TorqueChange(in, dq, dqdot, command);
  });
}

Vec InverseDynamicsDrift::Acceleration(const Vec& torque,
                                       const std::optional<TimeWindow>& window) const {
  return MaxOver(window, [&](const Instant& in) -> Vec { return in.minv * torque; });
}

}  // namespace tsm
