#include "tsm/study/falsifier.h"

#include <algorithm>

#include "tsm/common/random.h"
#include "tsm/io/scenario_json.h"
#include "tsm/tune/batch_cmaes.h"

namespace tsm {
namespace {

// The stream of the seed the one noise realisation of the search comes from.
constexpr std::uint64_t kNoiseStream = 0x6e6f697365ULL;
// Random samples run between two looks at the stop flag.
constexpr int kRandomChunk = 64;
// A uniform sample beyond this adds little before the search takes over.
constexpr int kMostWarmStart = 2000;

template <typename Job>
void RunAll(ThreadPool* pool, std::size_t count, const Job& job) {
  if (pool) {
    pool->ForEach(count, [&](std::size_t k) { job(k); });
  } else {
    for (std::size_t k = 0; k < count; ++k) job(k);
  }
}

RandomComparison RandomStudy(const ProblemSpec& spec, const RobustnessSetup& setup,
                             const FalsifyOptions& o) {
  RandomComparison c;
  const int samples = o.random_samples > 0 ? o.random_samples : o.budget;
  std::vector<RunMargin> margins(static_cast<std::size_t>(samples));
  int done = 0;
  while (done < samples && !(o.stop && o.stop->load())) {
    const int count = std::min(kRandomChunk, samples - done);
    RunAll(o.pool, static_cast<std::size_t>(count), [&](std::size_t k) {
      const std::uint64_t index = static_cast<std::uint64_t>(done) + k;
      margins[index] = MarginUnder(spec,
                                   DrawSample(setup.sampling, spec.disturbance.bound,
                                              spec.simulation.horizon, o.seed, index),
                                   false);
    });
    done += count;
    if (o.progress) o.progress("random", done, samples);
  }
  c.samples = done;
  for (int i = 0; i < done; ++i) {
    c.margins.push_back(margins[i].value);
    if (margins[i].value < margins[c.worst].value) c.worst = static_cast<std::size_t>(i);
  }
  if (done > 0) c.worst_margin = margins[c.worst];
  return c;
}

}  // namespace

int FalsifyResult::violations() const {
  return static_cast<int>(
      std::count_if(margins.begin(), margins.end(), [](double m) { return m < 0.0; }));
}

RunMargin MarginUnder(const ProblemSpec& spec, const Sample& sample, bool record,
                      SpecSimulation* run) {
  ErrorMaxima after(spec.dof, spec.settle_deadline.value_or(0.0));
  SpecSimulation sim = SimulateSample(spec, sample, record, {&after});
  RunMargin m = MarginOf(spec, sim.result.status, sim.joints, after, spec.simulation.horizon);
  if (run) *run = std::move(sim);
  return m;
}

FalsifyResult Falsify(const ProblemSpec& spec, const RobustnessSetup& setup,
                      const FalsifyOptions& o) {
  const FalsifySpace space(setup.sampling, spec.disturbance.bound, spec.simulation, o.family,
                           o.segments, Rng(o.seed, kNoiseStream).NextU64() & kMaxScenarioSeed);
  std::vector<RunMargin> margins;
  const BatchObjective f = [&](const std::vector<std::vector<double>>& xs) {
    std::vector<RunMargin> batch(xs.size());
    RunAll(o.pool, xs.size(), [&](std::size_t k) {
      batch[k] = MarginUnder(spec, ToSample(space.Decode(xs[k])), false);
    });
    std::vector<double> values;
    for (RunMargin& m : batch) {
      values.push_back(m.value);
      margins.push_back(std::move(m));
    }
    return values;
  };
  BatchSearchOptions bo;
  bo.budget = o.budget;
  bo.warm_start = std::clamp(static_cast<int>(o.warm_fraction * o.budget), 1, kMostWarmStart);
  bo.seed = o.seed;
  bo.stop = o.stop;
  if (o.progress) bo.progress = [&](int done, int total) { o.progress("search", done, total); };
  const BatchSearchResult found = MinimizeWithCmaes(space.dimension(), f, bo);

  FalsifyResult r;
  r.coordinates = space.names();
  r.margins = found.values;
  r.restarts = found.restarts;
  r.first_population = found.first_population;
  r.interrupted = found.interrupted;
  if (found.values.empty()) return r;
  const std::size_t best = found.best();
  r.worst = {found.xs[best], space.Decode(found.xs[best]), margins[best]};
  MarginUnder(spec, ToSample(r.worst.scenario), true, &r.worst_run);
  if (o.compare_random && !r.interrupted) {
    r.random = RandomStudy(spec, setup, o);
    r.interrupted = o.stop && o.stop->load();
  }
  return r;
}

}  // namespace tsm
