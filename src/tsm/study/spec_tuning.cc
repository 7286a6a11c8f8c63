#include "tsm/study/spec_tuning.h"

#include "tsm/spec/design_spec.h"
#include "tsm/spec/robustness_spec.h"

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

namespace {

// The worst case found as a tuning scenario: the plant's links scaled, the
// scenario's disturbance at the spec's level, its initial state.
Scenario AsTuningScenario(const ProblemSpec& spec, const Realisation& r, const std::string& name) {
  const Sample sample = ToSample(r);
  return {name, spec.plant->WithScaledLinks(r.link_factors),
          Disturbance{spec.disturbance.disturbance.level, sample.signals}, spec.q0 + r.q0_offset,
          spec.qdot0 + r.qdot0_offset};
}

// Falsifies the answer of round `round`; false when interrupted.
bool FalsifyAnswer(const ProblemSpec& spec, const TuningSetup& setup, const Gains& gains, int round,
                   const SpecTuningOptions& options, FalsifyRound& out) {
  ProblemSpec tuned = WithGains(spec, gains);
  if (setup.deployment) tuned.simulation = *setup.deployment;
  FalsifyOptions o;
  o.budget = setup.falsify->budget;
  o.seed = setup.options.seed + static_cast<std::uint64_t>(round);
  o.family = setup.falsify->family;
  o.segments = setup.falsify->segments;
  o.compare_random = false;
  o.pool = setup.problem.pool.get();
  o.stop = options.stop;
  if (options.falsify_progress)
    o.progress = [&](const std::string&, int done, int total) {
      options.falsify_progress(done, total);
    };
  const FalsifyResult f = Falsify(tuned, MakeRobustnessSetup(tuned), o);
  out = {f.evaluations(), f.worst.margin, f.worst.scenario, ""};
  return !f.interrupted;
}

}  // namespace

SpecTuning TuneSpec(const ProblemSpec& spec, TuningSetup setup, const SpecTuningOptions& options) {
  setup.options.stop = options.stop;
  setup.options.progress = options.progress;
  SpecTuning out{setup, {}, std::nullopt, {}, false, {}};
  const std::optional<Gains> start = setup.options.start;
  for (int round = 1;; ++round) {
    out.result = Tune(out.setup.problem, out.setup.options);
    if (out.result.status == TuningStatus::kInterrupted) {
      out.interrupted = true;
      return out;
    }
    if (!setup.falsify || out.result.status != TuningStatus::kOk) break;
    FalsifyRound r;
    if (!FalsifyAnswer(spec, out.setup, *out.result.gains, round, options, r)) {
      out.interrupted = true;
      return out;
    }
    const bool again = r.margin.value < 0.0 && round < setup.falsify->rounds;
    if (again) {
      r.added = "falsified_" + std::to_string(round);
      out.setup.problem.scenarios.push_back(AsTuningScenario(spec, r.scenario, r.added));
      out.setup.options.start = out.result.gains;
    }
    out.falsify_rounds.push_back(std::move(r));
    if (!again) break;
  }
  out.setup.options.start = start;  // the baseline is the spec's own controller
  if (start && out.result.status != TuningStatus::kAnalyticallyInfeasible) {
    out.baseline = out.setup.problem.Evaluate(*start, &out.setup.options.verify);
  }
  if (out.result.status == TuningStatus::kOk && options.sweep_rates) {
    out.rates =
        SweepGainsRates(spec, out.setup, *out.result.gains, options.stop, options.rate_progress);
    out.interrupted = options.Stopped();
  }
  return out;
}

}  // namespace tsm
