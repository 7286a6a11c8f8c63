#pragma once
// How far the law's input may be from the true state in a sampled
// implementation (SimulationOptions): the bounds the certificate of the
// sampled law takes (design/sampled_certificate.h, docs/sampled_certificate.md).
// Gaussian measurement noise is taken as bounded at kNoiseSigmas standard
// deviations; a q̇ estimate from differences of q inherits the error of q
// divided by T and lags by a fraction of a sample (by its filter's lag).
#include <string>
#include <vector>

#include "tsm/design/sampled_certificate.h"
#include "tsm/sim/simulation_options.h"

namespace tsm {

/// Gaussian measurement noise is bounded at this many standard deviations.
inline constexpr double kNoiseSigmas = 5.0;

struct SampledErrorBounds {
  double period = 0.0;                          ///< T [s]
  std::vector<SampledMeasurement> measurement;  ///< per joint (qddot_ref left 0)
  std::string reason;  ///< non-empty: the implementation has no bound the certificate can use
};

/// The bounds of the sampled implementation `sampled` of n joints.
SampledErrorBounds ErrorBoundsOf(const SimulationOptions& sampled, int n);

}  // namespace tsm
