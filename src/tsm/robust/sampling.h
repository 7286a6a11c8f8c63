#pragma once
// What a Monte-Carlo robustness study varies, and one draw of it.
//
// Every sample is a pure function of (seed, index): its parameters come from
// the portable stream Rng(seed, index) (common/random.h), drawn in a fixed
// order, so any sample can be replayed alone and results do not depend on
// the thread count or the order in which samples complete.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/sim/closed_loop.h"
#include "tsm/sim/simulation_options.h"

namespace tsm {

/// Limits of a study's sample count and seed (a seed is exact as a JSON double).
inline constexpr std::uint64_t kMaxSamples = 100000000;
inline constexpr std::uint64_t kMaxSeed = std::uint64_t{1} << 53;

/// Disturbance shapes a sample can draw, each within the declared bound.
enum class DisturbanceFamily {
  kConstant,     ///< c with |c| = a·bound, random sign
  kSinusoids,    ///< 1..max_sinusoids sinusoids, Σ amplitudes = a·bound
  kStep,         ///< ±a·bound from a random time on
  kBandLimited,  ///< seeded band-limited noise of amplitude a·bound
};

std::string ToString(DisturbanceFamily family);

struct SamplingConfig {
  /// Every link mass and inertia of the simulated plant is multiplied by a
  /// factor drawn uniformly in [1 − p, 1 + p] (one factor per link); the
  /// controller keeps its nominal model.
  double link_scale = 0.1;
  std::vector<DisturbanceFamily> families = {
      DisturbanceFamily::kConstant, DisturbanceFamily::kSinusoids, DisturbanceFamily::kStep,
      DisturbanceFamily::kBandLimited};
  /// The fraction a of the declared bound, drawn uniformly per joint.
  double amplitude_min = 0.5, amplitude_max = 1.0;
  double frequency_min_hz = 0.05, frequency_max_hz = 2.0;  ///< sinusoids
  int max_sinusoids = 3;
  double band_low_hz = 0.5, band_high_hz = 10.0;  ///< band-limited noise
  int band_components = 4;
  /// Half-widths of the initial-state box around the spec's q0, q̇0.
  Vec q0_offset, qdot0_offset;
  /// Measurement-noise σ per joint, drawn uniformly in [min, max] per sample
  /// (sampled implementations only).
  Vec noise_q_min, noise_q_max, noise_qdot_min, noise_qdot_max;

  /// Throws InvalidArgument naming the offending field as the spec's
  /// robustness section spells it (e.g. "disturbance.band_hz").
  void Validate(int dof) const;
};

/// One draw of the study.
struct Sample {
  std::uint64_t index = 0;
  Vec link_factors;  ///< per link
  DisturbanceFamily family = DisturbanceFamily::kConstant;
  std::vector<std::shared_ptr<const DisturbanceSignal>> signals;
  Vec amplitude_fraction;  ///< a per joint
  Vec q0_offset, qdot0_offset;
  Vec noise_sigma_q, noise_sigma_qdot;
  std::uint64_t noise_seed = 0;
};

/// Sample `index` of the study `seed`. `bound` is the declared disturbance
/// bound per joint (at the spec's level); `horizon` bounds step times.
Sample DrawSample(const SamplingConfig& config, const Vec& bound, double horizon,
                  std::uint64_t seed, std::uint64_t index);

/// `base` with the sample's plant, disturbance signals and initial state.
/// `plant` is base.plant with the sample's link factors (shared by the
/// variants of one sample).
ClosedLoop ApplySample(const ClosedLoop& base, const Sample& sample,
                       std::shared_ptr<const Manipulator> plant);
/// `base` with the sample's measurement noise when sampled.
SimulationOptions ApplySample(const SimulationOptions& base, const Sample& sample);

}  // namespace tsm
