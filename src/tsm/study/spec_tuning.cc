#include "tsm/study/spec_tuning.h"

namespace tsm {

GainsRates SweepGainsRates(const ProblemSpec& spec, const TuningSetup& setup, const Gains& tuned,
                           const std::atomic<bool>* stop,
                           const std::function<void(int, int)>& progress) {
  RateSweepOptions options;
  options.stop = stop;
  options.progress = progress;
  options.certify =
      false;  // the gains file records the simulated answer (and the certificate at the deployment)
  const RateSweepBase base = MakeRateSweepBase(spec, setup.deployment);
  GainsRates rates;
  rates.tuned = SweepRates(setup.problem, tuned, base, options);
  if (setup.options.start)
    rates.baseline = SweepRates(setup.problem, *setup.options.start, base, options);
  return rates;
}

SpecTuning TuneSpec(const ProblemSpec& spec, TuningSetup setup, const SpecTuningOptions& options) {
  setup.options.stop = options.stop;
  setup.options.progress = options.progress;
  SpecTuning out{Tune(setup.problem, setup.options), std::nullopt, {}, false};
  if (out.result.status == TuningStatus::kInterrupted) {
    out.interrupted = true;
    return out;
  }
  if (setup.options.start && out.result.status != TuningStatus::kAnalyticallyInfeasible) {
    out.baseline = setup.problem.Evaluate(*setup.options.start, &setup.options.verify);
  }
  if (out.result.status == TuningStatus::kOk) {
    out.rates =
        SweepGainsRates(spec, setup, *out.result.gains, options.stop, options.rate_progress);
    out.interrupted = options.stop && options.stop->load();
  }
  return out;
}

}  // namespace tsm
