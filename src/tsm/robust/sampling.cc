#include "tsm/robust/sampling.h"

#include <algorithm>
#include <cmath>

#include "tsm/common/error.h"
#include "tsm/common/random.h"

namespace tsm {

namespace {

constexpr double kTwoPi = 6.283185307179586;

void RequireRange(double lo, double hi, const std::string& field) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi)) {
    throw InvalidArgument(field, "expected a range [min, max] with min <= max, found [" +
                                     FormatValue(lo) + ", " + FormatValue(hi) + "]");
  }
}

void RequireNonNegative(const Vec& v, int dof, const std::string& field) {
  if (v.size() != dof) {
    throw InvalidArgument(
        field, "expected " + std::to_string(dof) + " values, found " + std::to_string(v.size()));
  }
  for (int i = 0; i < dof; ++i) {
    if (!(v(i) >= 0.0 && std::isfinite(v(i)))) {
      throw InvalidArgument(field + "[" + std::to_string(i) + "]",
                            "expected a finite value >= 0, found " + FormatValue(v(i)));
    }
  }
}

void RequireOrdered(const Vec& lo, const Vec& hi, int dof, const std::string& field) {
  RequireNonNegative(lo, dof, field + ".min");
  RequireNonNegative(hi, dof, field + ".max");
  for (int i = 0; i < dof; ++i) RequireRange(lo(i), hi(i), field + "[" + std::to_string(i) + "]");
}

Vec UniformVec(Rng& rng, const Vec& lo, const Vec& hi) {
  Vec v(lo.size());
  for (int i = 0; i < lo.size(); ++i) v(i) = rng.Uniform(lo(i), hi(i));
  return v;
}

double RandomSign(Rng& rng) { return rng.Uniform() < 0.5 ? -1.0 : 1.0; }

/// Signals of the drawn family with per-joint amplitude a_i = fraction_i · bound_i.
std::vector<std::shared_ptr<const DisturbanceSignal>> DrawSignals(const SamplingConfig& c,
                                                                  DisturbanceFamily family,
                                                                  const Vec& amplitude,
                                                                  double horizon, Rng& rng) {
  const int n = static_cast<int>(amplitude.size());
  std::vector<std::shared_ptr<const DisturbanceSignal>> out;
  switch (family) {
    case DisturbanceFamily::kConstant: {
      Vec value(n);
      for (int i = 0; i < n; ++i) value(i) = RandomSign(rng) * amplitude(i);
      out.push_back(std::make_shared<ConstantDisturbance>(value));
      break;
    }
    case DisturbanceFamily::kSinusoids: {
      const int m = 1 + static_cast<int>(rng.Uniform() * c.max_sinusoids);
      Mat weight(n, m);
      for (int i = 0; i < n; ++i) {
        for (int k = 0; k < m; ++k) weight(i, k) = rng.Uniform(0.1, 1.0);
        weight.row(i) /= weight.row(i).sum();
      }
      for (int k = 0; k < m; ++k) {
        Vec a(n), omega(n), phase(n);
        for (int i = 0; i < n; ++i) {
          a(i) = amplitude(i) * weight(i, k);
          omega(i) = kTwoPi * rng.Uniform(c.frequency_min_hz, c.frequency_max_hz);
          phase(i) = rng.Uniform(0.0, kTwoPi);
        }
        out.push_back(std::make_shared<SinusoidDisturbance>(a, omega, phase));
      }
      break;
    }
    case DisturbanceFamily::kStep: {
      for (int i = 0; i < n; ++i) {
        Vec value = Vec::Zero(n);
        value(i) = RandomSign(rng) * amplitude(i);
        out.push_back(std::make_shared<StepDisturbance>(value, rng.Uniform(0.0, horizon)));
      }
      break;
    }
    case DisturbanceFamily::kBandLimited:
      out.push_back(std::make_shared<BandLimitedNoise>(amplitude, c.band_low_hz, c.band_high_hz,
                                                       c.band_components, rng.NextU64()));
      break;
  }
  return out;
}

}  // namespace

std::string ToString(DisturbanceFamily family) {
  switch (family) {
    case DisturbanceFamily::kConstant:
      return "constant";
    case DisturbanceFamily::kSinusoids:
      return "sinusoids";
    case DisturbanceFamily::kStep:
      return "step";
    case DisturbanceFamily::kBandLimited:
      return "band_limited";
  }
  return "unknown";
}

void SamplingConfig::Validate(int dof) const {
  if (!(link_scale >= 0.0 && link_scale < 1.0)) {
    throw InvalidArgument("link_scale_percent", "expected a percentage in [0, 100), found " +
                                                    FormatValue(100.0 * link_scale));
  }
  if (families.empty())
    throw InvalidArgument("disturbance.families", "expected at least one family");
  RequireRange(amplitude_min, amplitude_max, "disturbance.amplitude_fraction");
  if (amplitude_min < 0.0 || amplitude_max > 1.0) {
    throw InvalidArgument("disturbance.amplitude_fraction",
                          "expected fractions of the declared bound in [0, 1], found [" +
                              FormatValue(amplitude_min) + ", " + FormatValue(amplitude_max) + "]");
  }
  RequireRange(frequency_min_hz, frequency_max_hz, "disturbance.frequency_hz");
  RequireRange(band_low_hz, band_high_hz, "disturbance.band_hz");
  if (frequency_min_hz <= 0.0) {
    throw InvalidArgument("disturbance.frequency_hz",
                          "expected frequencies > 0 Hz, found " + FormatValue(frequency_min_hz));
  }
  if (band_low_hz <= 0.0) {
    throw InvalidArgument("disturbance.band_hz",
                          "expected frequencies > 0 Hz, found " + FormatValue(band_low_hz));
  }
  if (max_sinusoids < 1)
    throw InvalidArgument("disturbance.max_sinusoids", "expected an integer >= 1");
  if (band_components < 1)
    throw InvalidArgument("disturbance.band_components", "expected an integer >= 1");
  RequireNonNegative(q0_offset, dof, "initial_state.q");
  RequireNonNegative(qdot0_offset, dof, "initial_state.qdot");
  RequireOrdered(noise_q_min, noise_q_max, dof, "measurement_noise.q");
  RequireOrdered(noise_qdot_min, noise_qdot_max, dof, "measurement_noise.qdot");
}

Sample DrawSample(const SamplingConfig& c, const Vec& bound, double horizon, std::uint64_t seed,
                  std::uint64_t index) {
  const int n = static_cast<int>(bound.size());
  Rng rng(seed, index);
  Sample s;
  s.index = index;
  s.link_factors =
      UniformVec(rng, Vec::Constant(n, 1.0 - c.link_scale), Vec::Constant(n, 1.0 + c.link_scale));
  const auto pick = static_cast<size_t>(rng.Uniform() * static_cast<double>(c.families.size()));
  s.family = c.families[std::min(pick, c.families.size() - 1)];
  s.amplitude_fraction =
      UniformVec(rng, Vec::Constant(n, c.amplitude_min), Vec::Constant(n, c.amplitude_max));
  s.q0_offset = UniformVec(rng, -c.q0_offset, c.q0_offset);
  s.qdot0_offset = UniformVec(rng, -c.qdot0_offset, c.qdot0_offset);
  s.noise_sigma_q = UniformVec(rng, c.noise_q_min, c.noise_q_max);
  s.noise_sigma_qdot = UniformVec(rng, c.noise_qdot_min, c.noise_qdot_max);
  s.noise_seed = rng.NextU64();
  // Drawn last: the families consume different numbers of values.
  s.signals =
      DrawSignals(c, s.family, s.amplitude_fraction.cwiseProduct(bound.cwiseAbs()), horizon, rng);
  return s;
}

ClosedLoop ApplySample(const ClosedLoop& base, const Sample& sample,
                       std::shared_ptr<const Manipulator> plant) {
  ClosedLoop loop = base;
  loop.plant = std::move(plant);
  loop.disturbance.signals = sample.signals;
  loop.q0 = base.q0 + sample.q0_offset;
  loop.qdot0 = base.qdot0 + sample.qdot0_offset;
  return loop;
}

SimulationOptions ApplySample(const SimulationOptions& base, const Sample& sample) {
  SimulationOptions options = base;
  const bool noisy =
      (sample.noise_sigma_q.array() > 0.0).any() || (sample.noise_sigma_qdot.array() > 0.0).any();
  options.noise_sigma_q = options.noise_sigma_qdot = Vec();  // σ = 0 draws no noise
  if (options.implementation == Implementation::kSampled && noisy) {
    options.noise_sigma_q = sample.noise_sigma_q;
    options.noise_sigma_qdot = sample.noise_sigma_qdot;
    options.noise_seed = sample.noise_seed;
  }
  return options;
}

}  // namespace tsm
