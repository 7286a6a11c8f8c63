#pragma once
// One realisation of the uncertainty a spec's robustness section declares,
// held as its parameters so that it can be written, read back and replayed
// bit for bit (`tsm-tune simulate SPEC --scenario FILE`): the worst case the
// falsifier finds (study/falsifier.h).
#include <cstdint>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/robust/sampling.h"

namespace tsm {

struct Realisation {
  Vec link_factors;             ///< per link, multiplies mass and inertia
  Vec q0_offset, qdot0_offset;  ///< added to the spec's q0, q̇0
  /// Measurement-noise σ per joint (sampled implementations only; empty: none).
  Vec noise_sigma_q, noise_sigma_qdot;
  std::uint64_t noise_seed = 0;
  /// Per joint, a staircase (sim/disturbance.h, PiecewiseConstantDisturbance);
  /// empty: none.
  std::vector<std::vector<double>> step_times, step_values;
  /// Per joint a sin(ω t + φ); empty: none.
  Vec sine_amplitude, sine_omega, sine_phase;

  int dof() const { return static_cast<int>(link_factors.size()); }
  /// Throws InvalidArgument naming the field when sizes disagree with `dof`
  /// or a value is out of its range (factors > 0, σ >= 0, times increasing).
  void Validate(int dof) const;
};

/// The scenario as the sample the study's runner applies (robust/sampling.h).
Sample ToSample(const Realisation& scenario);

}  // namespace tsm
