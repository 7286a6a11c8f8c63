#pragma once
// Disturbance signals. Each is a pure function of time (so it can be
// evaluated anywhere the integrator needs it, from any thread) and declares
// a bound on its magnitude per joint.
//
// Level "torque": the plant sees M q̈ + C q̇ + G = τ + τ_d(t).
// Level "acceleration": the plant sees q̈ = M⁻¹(τ − C q̇ − G) + d(t), i.e.
// τ_d = M(q) d(t). With plant = nominal this is exactly the paper's lumped
// disturbance M0⁻¹(τ_d − F) = d (eq. 25); with a different plant the model
// error F adds to it.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tsm/common/types.h"

namespace tsm {

enum class DisturbanceLevel { kTorque, kAcceleration };

class DisturbanceSignal {
 public:
  virtual ~DisturbanceSignal() = default;
  virtual int dof() const = 0;
  /// Value at time t [N·m or rad/s², by level].
  Vec Evaluate(double t) const {
    Vec out(dof());
    DoEvaluate(t, out.data());
    return out;
  }
  /// The same written into out[0 .. dof()): the simulator's per-stage form,
  /// which fills its cache entry without a returned vector and a copy.
  void EvaluateInto(double t, double* out) const { DoEvaluate(t, out); }
  /// sup_t |value|, per joint.
  virtual Vec Bound() const = 0;
  /// True when `other` is known to give bit for bit the same values at every
  /// t (then a simulation against it need not be repeated). By default only
  /// the same object is.
  virtual bool SameAs(const DisturbanceSignal& other) const { return this == &other; }

 protected:
  /// Writes the value at t into out[0 .. dof()).
  virtual void DoEvaluate(double t, double* out) const = 0;
};

/// a sin(ω t + φ) per joint.
class SinusoidDisturbance final : public DisturbanceSignal {
 public:
  SinusoidDisturbance(Vec amplitude, Vec omega, Vec phase);
  int dof() const override { return static_cast<int>(amplitude_.size()); }
  Vec Bound() const override { return amplitude_.cwiseAbs(); }
  bool SameAs(const DisturbanceSignal& other) const override;

 protected:
  void DoEvaluate(double t, double* out) const override;

 private:
  Vec amplitude_, omega_, phase_;
};

/// A constant c per joint.
class ConstantDisturbance final : public DisturbanceSignal {
 public:
  explicit ConstantDisturbance(Vec value) : value_(std::move(value)) {}
  int dof() const override { return static_cast<int>(value_.size()); }
  Vec Bound() const override { return value_.cwiseAbs(); }
  bool SameAs(const DisturbanceSignal& other) const override;

 protected:
  void DoEvaluate(double t, double* out) const override;

 private:
  Vec value_;
};

/// 0 before t_step, c from t_step on.
class StepDisturbance final : public DisturbanceSignal {
 public:
  StepDisturbance(Vec value, double time);
  int dof() const override { return static_cast<int>(value_.size()); }
  Vec Bound() const override { return value_.cwiseAbs(); }
  bool SameAs(const DisturbanceSignal& other) const override;

 protected:
  void DoEvaluate(double t, double* out) const override;

 private:
  Vec value_;
  double time_;
};

/// Per joint, a staircase: values[i][k] on [times[i][k-1], times[i][k]) (the
/// first from −∞, the last to +∞); times increasing. The falsifier's
/// adversarial family (piecewise constant and bang-bang at ±bound).
class PiecewiseConstantDisturbance final : public DisturbanceSignal {
 public:
  /// values[i].size() == times[i].size() + 1 for every joint i.
  PiecewiseConstantDisturbance(std::vector<std::vector<double>> times,
                               std::vector<std::vector<double>> values);
  int dof() const override { return static_cast<int>(values_.size()); }
  Vec Bound() const override;
  bool SameAs(const DisturbanceSignal& other) const override;
  const std::vector<std::vector<double>>& times() const { return times_; }
  const std::vector<std::vector<double>>& values() const { return values_; }

 protected:
  void DoEvaluate(double t, double* out) const override;

 private:
  std::vector<std::vector<double>> times_, values_;
};

/// Seeded band-limited noise: per joint, a sum of `components` sinusoids of
/// amplitude A/components with frequencies drawn uniformly in
/// [f_low, f_high] Hz and uniform phases. Smooth, bounded by A, and a pure
/// function of (seed, t). The sines are FastSin's (within 2e-16 of
/// std::sin, at less than half the cost: the signal is evaluated at every
/// RK4 stage of every sample of a robustness study).
class BandLimitedNoise final : public DisturbanceSignal {
 public:
  BandLimitedNoise(Vec amplitude, double f_low_hz, double f_high_hz, int components,
                   std::uint64_t seed);
  int dof() const override { return static_cast<int>(amplitude_.size()); }
  Vec Bound() const override { return amplitude_.cwiseAbs(); }

 protected:
  void DoEvaluate(double t, double* out) const override;

 private:
  Vec amplitude_;
  int components_;
  std::vector<double> omega_, phase_;  // [joint * components + k]
};

/// The disturbance of one simulation: a level and a sum of signals.
struct Disturbance {
  DisturbanceLevel level = DisturbanceLevel::kAcceleration;
  std::vector<std::shared_ptr<const DisturbanceSignal>> signals;

  /// Σ signals(t); zero vector of size n when there are none.
  Vec Evaluate(double t, int n) const {
    Vec out;
    EvaluateInto(t, n, out);
    return out;
  }
  /// The same written into out (resized to n; each signal has n joints, as
  /// ClosedLoop::Validate requires). One signal, the usual case, writes
  /// straight into out: inline, without a sum.
  void EvaluateInto(double t, int n, Vec& out) const {
    out.resize(n);
    if (signals.size() == 1) {
      signals.front()->EvaluateInto(t, out.data());
    } else {
      SumInto(t, out);
    }
  }
  /// Σ of the signals' declared bounds.
  Vec SignalBound(int n) const;
  /// Same level and, in the same order, signals that are SameAs each other.
  bool SameAs(const Disturbance& other) const;
  /// Σ signals(t) into out (of size n), zero when there are none: the sum
  /// that EvaluateInto leaves out of line.
  void SumInto(double t, Vec& out) const;
};

std::string ToString(DisturbanceLevel level);

}  // namespace tsm
