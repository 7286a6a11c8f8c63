#pragma once
// Minimising a function of x ∈ [0, 1]^m whose values come in batches (e.g.
// simulations run in parallel) with pagmo2's CMA-ES and IPOP restarts
// (Auger & Hansen 2005: each restart from a fresh uniform population of
// twice the size). pagmo 2.19's CMA-ES evaluates one point at a time; a
// generation draws all its points before it evaluates any, so each
// generation is first drawn on a copy of the algorithm, the points are
// evaluated as one batch, and the real algorithm then reads the values back.
// The result is the same whatever runs the batch, and a pure function of the
// seed.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tsm/common/run_control.h"

namespace tsm {

/// Values of `xs` to minimise, one per point, in order (finite; a failure
/// is a large value, not NaN).
using BatchObjective = std::function<std::vector<double>(const std::vector<std::vector<double>>&)>;

struct BatchSearchOptions
    : RunControl {     ///< stop: between batches; progress: (evaluations, budget)
  int budget = 1000;   ///< evaluations in all, the warm start included
  int warm_start = 0;  ///< uniform random points evaluated first (at least the population)
  std::uint64_t seed = 1;
  double sigma0 = 0.3;  ///< initial step, as a fraction of the unit box
};

struct BatchSearchResult {
  std::vector<std::vector<double>> xs;  ///< every point evaluated, in order
  std::vector<double> values;           ///< their values
  int restarts = 0;                     ///< CMA-ES runs after the first
  int first_population = 0;
  bool interrupted = false;
  std::size_t best() const;  ///< index of the lowest value (the first of equals)
};

BatchSearchResult MinimizeWithCmaes(int dimension, const BatchObjective& f,
                                    const BatchSearchOptions& options);

}  // namespace tsm
