#pragma once
// `tsm-tune falsify`: the search for the run of a spec that violates its
// specs most, over the uncertainty its robustness section declares
// (robust/falsify_space.h), by CMA-ES with IPOP restarts warm-started from a
// uniform sample (tune/batch_cmaes.h); every evaluation is a full
// simulation on the spec's implementation and engine, scored by the signed
// margin of study/spec_margin.h. Beside it, the spec's own Monte-Carlo
// sampling of the same budget and seed, scored alike.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/thread_pool.h"
#include "tsm/robust/falsify_space.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/study/spec_margin.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {

struct FalsifyOptions {
  int budget = 1000;  ///< simulations of the search
  std::uint64_t seed = 1;
  FalsifyFamily family = FalsifyFamily::kPiecewiseConstant;
  int segments = 8;            ///< K of the staircase families
  double warm_fraction = 0.1;  ///< of the budget: the uniform sample the search starts from
  bool compare_random = true;  ///< also run the study's own sampling on the same seed
  int random_samples = 0;      ///< its size (0: the budget)
  ThreadPool* pool = nullptr;  ///< runs each batch (none: the caller alone)
  const std::atomic<bool>* stop = nullptr;
  /// After each batch: (what, done, total), what = "search" or "random".
  std::function<void(const std::string&, int, int)> progress;
};

struct FalsifyCase {
  std::vector<double> x;  ///< in the search box
  Realisation scenario;
  RunMargin margin;
};

struct RandomComparison {
  int samples = 0;
  std::vector<double> margins;  ///< per sample index
  std::size_t worst = 0;        ///< index of the least margin
  RunMargin worst_margin;
};

struct FalsifyResult {
  std::vector<std::string> coordinates;  ///< FalsifySpace::names()
  std::vector<double> margins;           ///< per evaluation, in order
  FalsifyCase worst;
  SpecSimulation worst_run;  ///< the worst case run again, its trajectory recorded
  int restarts = 0, first_population = 0;
  bool interrupted = false;
  std::optional<RandomComparison> random;

  int evaluations() const { return static_cast<int>(margins.size()); }
  int violations() const;  ///< evaluations with a margin < 0
};

/// One round of falsification-guided tuning (study/spec_tuning.h): what the
/// falsifier found for that round's answer.
struct FalsifyRound {
  int evaluations = 0;
  RunMargin margin;      ///< the least margin found
  Realisation scenario;  ///< where
  std::string added;     ///< the tuning scenario it became; empty: none
};

/// Throws SpecError for a spec without specs to falsify.
FalsifyResult Falsify(const ProblemSpec& spec, const RobustnessSetup& setup,
                      const FalsifyOptions& options);

/// The margin of one run of `spec` under `sample` (what every evaluation
/// computes), and the run.
RunMargin MarginUnder(const ProblemSpec& spec, const Sample& sample, bool record,
                      SpecSimulation* run = nullptr);

}  // namespace tsm
