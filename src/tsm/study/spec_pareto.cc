#include "tsm/study/spec_pareto.h"

#include <stdexcept>

#include "tsm/study/rate_sweep.h"

namespace tsm {

SpecPareto TuneSpecPareto(const ProblemSpec& spec, TuningSetup setup,
                          const SpecParetoOptions& options) {
  if (!setup.pareto) throw std::logic_error("TuneSpecPareto needs tuning.objectives");
  setup.options.stop = options.stop;
  setup.options.progress = options.progress;
  const RateSweepBase base = MakeRateSweepBase(spec, setup.deployment);
  setup.pareto->min_sample_rate = [&base](const TuningProblem& p, const Gains& g) {
    return LowestSampleRate(p, g, base);
  };
  SpecPareto out;
  out.result = TunePareto(setup.problem, setup.options, *setup.pareto);
  if (out.result.status != TuningStatus::kOk) return out;
  std::optional<Evaluation> baseline;
  if (setup.options.start)
    baseline = setup.problem.Evaluate(*setup.options.start, &setup.options.verify);
  out.file = MakeParetoFile(spec, setup, out.result, baseline);
  return out;
}

}  // namespace tsm
