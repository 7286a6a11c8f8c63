#include "tsm/sim/disturbance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tsm/common/bit_equal.h"
#include "tsm/common/error.h"
#include "tsm/common/fast_sine.h"
#include "tsm/common/random.h"

namespace tsm {

SinusoidDisturbance::SinusoidDisturbance(Vec amplitude, Vec omega, Vec phase)
    : amplitude_(std::move(amplitude)), omega_(std::move(omega)), phase_(std::move(phase)) {}

void SinusoidDisturbance::DoEvaluate(double t, double* out) const {
  double arg = 0.0, sn = 0.0;
  for (int i = 0; i < dof(); ++i) {
    const double arg_i = omega_(i) * t + phase_(i);
    if (i == 0 || arg_i != arg) {  // joints in phase share one sine
      arg = arg_i;
      sn = std::sin(arg);
    }
    out[i] = amplitude_(i) * sn;
  }
}

bool SinusoidDisturbance::SameAs(const DisturbanceSignal& other) const {
  const auto* o = dynamic_cast<const SinusoidDisturbance*>(&other);
  return o && BitEqual(amplitude_, o->amplitude_) && BitEqual(omega_, o->omega_) &&
         BitEqual(phase_, o->phase_);
}

void ConstantDisturbance::DoEvaluate(double /*t*/, double* out) const {
  for (int i = 0; i < dof(); ++i) out[i] = value_(i);
}

bool ConstantDisturbance::SameAs(const DisturbanceSignal& other) const {
  const auto* o = dynamic_cast<const ConstantDisturbance*>(&other);
  return o && BitEqual(value_, o->value_);
}

StepDisturbance::StepDisturbance(Vec value, double time) : value_(std::move(value)), time_(time) {
  RequireAtLeast("time", time, 0.0);
}

void StepDisturbance::DoEvaluate(double t, double* out) const {
  for (int i = 0; i < dof(); ++i) out[i] = t >= time_ ? value_(i) : 0.0;
}

bool StepDisturbance::SameAs(const DisturbanceSignal& other) const {
  const auto* o = dynamic_cast<const StepDisturbance*>(&other);
  return o && BitEqual(value_, o->value_) && BitEqual(time_, o->time_);
}

BandLimitedNoise::BandLimitedNoise(Vec amplitude, double f_low_hz, double f_high_hz, int components,
                                   std::uint64_t seed)
    : amplitude_(std::move(amplitude)), components_(components) {
  RequireAtLeast("band_hz[0]", f_low_hz, 0.0);
  RequireGreater("band_hz[1]", f_high_hz, f_low_hz);
  if (components < 1)
    throw InvalidArgument("components", std::to_string(components) + " must be >= 1");
  Rng rng(seed, /*stream=*/0x6e6f697365ULL);
  for (int i = 0; i < dof() * components_; ++i) {
    omega_.push_back(2.0 * M_PI * rng.Uniform(f_low_hz, f_high_hz));
    phase_.push_back(2.0 * M_PI * rng.Uniform());
  }
}

void BandLimitedNoise::DoEvaluate(double t, double* out) const {
  for (int i = 0; i < dof(); ++i) {
    double sum = 0.0;
    for (int k = 0; k < components_; ++k) {
      const int idx = i * components_ + k;
      sum += FastSin(omega_[idx] * t + phase_[idx]);
    }
    out[i] = amplitude_(i) * sum / components_;
  }
}

PiecewiseConstantDisturbance::PiecewiseConstantDisturbance(std::vector<std::vector<double>> times,
                                                           std::vector<std::vector<double>> values)
    : times_(std::move(times)), values_(std::move(values)) {
  if (times_.size() != values_.size())
    throw std::invalid_argument("piecewise-constant disturbance: one list of times per joint");
  for (size_t i = 0; i < times_.size(); ++i) {
    if (values_[i].size() != times_[i].size() + 1 ||
        !std::is_sorted(times_[i].begin(), times_[i].end()))
      throw std::invalid_argument(
          "piecewise-constant disturbance: increasing times and one value more");
  }
}

void PiecewiseConstantDisturbance::DoEvaluate(double t, double* out) const {
  for (int i = 0; i < dof(); ++i) {
    const std::vector<double>& ti = times_[i];
    out[i] = values_[i][std::upper_bound(ti.begin(), ti.end(), t) - ti.begin()];
  }
}

Vec PiecewiseConstantDisturbance::Bound() const {
  Vec b = Vec::Zero(dof());
  for (int i = 0; i < b.size(); ++i) {
    for (double v : values_[i]) b(i) = std::max(b(i), std::abs(v));
  }
  return b;
}

bool PiecewiseConstantDisturbance::SameAs(const DisturbanceSignal& other) const {
  const auto* o = dynamic_cast<const PiecewiseConstantDisturbance*>(&other);
  auto same = [](const std::vector<std::vector<double>>& a,
                 const std::vector<std::vector<double>>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i].size() != b[i].size()) return false;
      for (size_t k = 0; k < a[i].size(); ++k) {
        if (!BitEqual(a[i][k], b[i][k])) return false;
      }
    }
    return true;
  };
  return o && same(times_, o->times_) && same(values_, o->values_);
}

void Disturbance::SumInto(double t, Vec& out) const {
  out.setZero();
  Vec term(out.size());
  for (const auto& signal : signals) {
    signal->EvaluateInto(t, term.data());
    out += term;
  }
}

Vec Disturbance::SignalBound(int n) const {
  Vec out = Vec::Zero(n);
  for (const auto& signal : signals) out += signal->Bound();
  return out;
}

bool Disturbance::SameAs(const Disturbance& other) const {
  if (level != other.level || signals.size() != other.signals.size()) return false;
  for (size_t i = 0; i < signals.size(); ++i) {
    if (!signals[i]->SameAs(*other.signals[i])) return false;
  }
  return true;
}

std::string ToString(DisturbanceLevel level) {
  return level == DisturbanceLevel::kTorque ? "torque" : "acceleration";
}

}  // namespace tsm
