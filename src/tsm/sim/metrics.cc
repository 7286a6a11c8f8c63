#include "tsm/sim/metrics.h"

#include <algorithm>
#include <cmath>

namespace tsm {

void BandHold::Observe(double t, double value) {
  if (!(std::fabs(value) <= band_)) {  // NaN is never inside the band
    held_from_.reset();
  } else if (!held_from_) {
    held_from_ = t;
  }
}

MetricsAccumulator::MetricsAccumulator(const MetricThresholds& thresholds, const TorqueLimit& limit,
                                       double horizon)
    : th_(thresholds),
      limit_(limit),
      horizon_(horizon),
      window_start_(std::max(0.0, horizon - thresholds.final_window)),
      rc_(1.0 / (2.0 * M_PI * thresholds.hf_cutoff_hz)) {
  const int n = static_cast<int>(th_.q_band.size());
  for (int i = 0; i < n; ++i) {
    JointState j;
    j.q = BandHold(th_.q_band(i));
    j.qdot = BandHold(th_.qdot_band(i));
    j.s = BandHold(th_.s_band(i));
    joints_.push_back(j);
  }
}

void MetricsAccumulator::Observe(const StepRecord& r) {
  const double dt = first_ ? 0.0 : r.t - last_t_;
  const bool in_window = r.t >= window_start_ - 1e-12;
  // Left-rectangle weights: the interval (t_(k-1), t_k] carries the torque
  // in force at t_(k-1), exact for the zero-order hold.
  const double window_dt = (!first_ && last_t_ >= window_start_ - 1e-12) ? dt : 0.0;
  window_time_ += window_dt;
  const double hp_gain = rc_ / (rc_ + dt);  // first-order high-pass, RC = 1/(2π f_c)
  for (size_t i = 0; i < joints_.size(); ++i) {
    JointState& j = joints_[i];
    JointMetrics& m = j.m;
    const double tau = r.tau(i);
    j.q.Observe(r.t, r.e(i));
    j.qdot.Observe(r.t, r.edot(i));
    j.s.Observe(r.t, r.s(i));
    m.max_abs_q_error = std::max(m.max_abs_q_error, std::fabs(r.e(i)));
    m.max_abs_qdot_error = std::max(m.max_abs_qdot_error, std::fabs(r.edot(i)));
    m.peak_torque = std::max(m.peak_torque, std::fabs(tau));
    if (in_window) {
      m.final_abs_q_error = std::max(m.final_abs_q_error, std::fabs(r.e(i)));
      m.final_abs_qdot_error = std::max(m.final_abs_qdot_error, std::fabs(r.edot(i)));
      m.final_abs_s = std::max(m.final_abs_s, std::fabs(r.s(i)));
    }
    if (!first_) {
      const double prev = j.last_tau;
      j.sum_tau2 += prev * prev * dt;
      if (limit_.Saturates(static_cast<int>(i), j.last_tau_cmd)) j.sat_time += dt;
      const double jump = std::fabs(tau - prev);
      j.tv_total += jump;
      if (window_dt > 0.0) j.tv_window += jump;
      j.hp = hp_gain * (j.hp + tau - prev);
      j.sum_hp2 += j.hp * j.hp * window_dt;
    }
    j.last_tau = tau;
    j.last_tau_cmd = r.tau_cmd(i);
  }
  first_ = false;
  last_t_ = r.t;
}

std::vector<JointMetrics> MetricsAccumulator::Finish(bool completed) const {
  std::vector<JointMetrics> out;
  const double elapsed = last_t_ > 0.0 ? last_t_ : 1.0;
  for (const JointState& j : joints_) {
    JointMetrics m = j.m;
    if (completed) {
      m.settle_time_q = j.q.settle_time();
      m.settle_time_qdot = j.qdot.settle_time();
      m.reach_time_s = j.s.settle_time();
    }
    m.rms_torque = std::sqrt(j.sum_tau2 / elapsed);
    m.saturation_fraction = j.sat_time / elapsed;
    m.torque_total_variation = j.tv_total;
    m.chattering_index = window_time_ > 0.0 ? j.tv_window / window_time_ : 0.0;
    m.tau_hf_rms = window_time_ > 0.0 ? std::sqrt(j.sum_hp2 / window_time_) : 0.0;
    out.push_back(m);
  }
  return out;
}

std::vector<JointMetrics> MetricsAccumulator::AtLeast() const {
  std::vector<JointMetrics> out = Finish(false);
  for (size_t i = 0; i < joints_.size(); ++i) {
    const JointState& j = joints_[i];
    out[i].settle_time_q = j.q.settle_time_at_least(last_t_);
    out[i].settle_time_qdot = j.qdot.settle_time_at_least(last_t_);
    out[i].rms_torque = std::sqrt(j.sum_tau2 / horizon_);
  }
  return out;
}

}  // namespace tsm
