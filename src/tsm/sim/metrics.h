#pragma once
// Per-joint closed-loop metrics, accumulated online from the observations of
// one run (no trajectory is stored).
//
// Definitions (t_k are the observation instants, T the horizon):
// - settle time into a band b: the first t_k after which |x| <= b at every
//   later observation up to T; empty when the band is not held at T or the
//   run ended early. Resolution: one observation interval.
// - reach time of |s| <= Δ: the settle time of s into the band Δ.
// - final_abs_*: max |q̃|, |q̃̇|, |s| over the final window [T − w, T].
// - peak_torque: max |τ| (applied) over the run; rms_torque: sqrt(∫τ² dt / T).
// - chattering_index: total variation Σ|τ_k − τ_(k−1)| over the final window
//   divided by its length [N·m/s]; torque_total_variation: the same over the
//   whole run, not divided [N·m].
// - tau_hf_rms: RMS over the final window of τ through a first-order
//   high-pass filter at hf_cutoff_hz [N·m] (torque content above the cutoff).
// - saturation_fraction: fraction of the time with |τ_cmd| above the limit.
#include <optional>
#include <vector>

#include "tsm/model/torque_limit.h"
#include "tsm/sim/observer.h"

namespace tsm {

struct MetricThresholds {
  Vec q_band;                 ///< |q̃| band per joint [rad]
  Vec qdot_band;              ///< |q̃̇| band per joint [rad/s]
  Vec s_band;                 ///< |s| band per joint (Δ of eq. 33)
  double final_window = 1.5;  ///< length w of the final window [s]
  double hf_cutoff_hz = 50.0;
};

struct JointMetrics {
  std::optional<double> settle_time_q, settle_time_qdot, reach_time_s;
  double final_abs_q_error = 0.0, final_abs_qdot_error = 0.0, final_abs_s = 0.0;
  double max_abs_q_error = 0.0, max_abs_qdot_error = 0.0;
  double peak_torque = 0.0, rms_torque = 0.0;
  double chattering_index = 0.0, torque_total_variation = 0.0, tau_hf_rms = 0.0;
  double saturation_fraction = 0.0;
};

/// Online settle-time tracker for one signal and band.
class BandHold {
 public:
  explicit BandHold(double band = 0.0) : band_(band) {}
  void Observe(double t, double value);
  /// The settle time, if the band is held at the last observation.
  std::optional<double> settle_time() const { return held_from_; }
  /// What the settle time will be at least, whatever comes after `t_last`,
  /// the last observation: the band entry when held, else past t_last.
  double settle_time_at_least(double t_last) const { return held_from_.value_or(t_last); }

 private:
  double band_;
  std::optional<double> held_from_;
};

class MetricsAccumulator final : public Observer {
 public:
  /// `horizon` fixes the final window [horizon − w, horizon].
  MetricsAccumulator(const MetricThresholds& thresholds, const TorqueLimit& limit, double horizon);
  void Observe(const StepRecord& r) override;
  /// Metrics per joint. When `completed` is false (the run ended before the
  /// horizon) every settle time is empty.
  std::vector<JointMetrics> Finish(bool completed) const;
  /// Per joint, lower bounds on what the completed run's metrics will be,
  /// from the observations so far: peak torque, RMS torque (∫τ² dt over the
  /// whole horizon) and the settle times. Other fields as Finish(false).
  std::vector<JointMetrics> AtLeast() const;
  double final_window_start() const { return window_start_; }

 private:
  struct JointState {
    BandHold q, qdot, s;
    double sum_tau2 = 0.0, sat_time = 0.0, tv_total = 0.0, tv_window = 0.0;
    double hp = 0.0, sum_hp2 = 0.0;
    double last_tau = 0.0, last_tau_cmd = 0.0;  ///< at the previous observation
    JointMetrics m;
  };
  MetricThresholds th_;
  TorqueLimit limit_;
  double horizon_, window_start_;
  double rc_;  ///< time constant of the high-pass filter [s]
  double window_time_ = 0.0;
  std::vector<JointState> joints_;
  bool first_ = true;
  double last_t_ = 0.0;
};

}  // namespace tsm
