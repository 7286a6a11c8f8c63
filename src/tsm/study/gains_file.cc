#include "tsm/study/gains_file.h"

#include "tsm/control/law_registry.h"
#include "tsm/spec/design_spec.h"
#include "tsm/tune/candidate_certificate.h"

namespace tsm {

SampleRateAnswer AnswerOf(const RateSweep& sweep) {
  return {sweep.min_sample_rate_hz, sweep.reason};
}

GainsFile MakeGainsFile(const ProblemSpec& spec, const TuningSetup& setup, const TuningResult& r,
                        const std::optional<Evaluation>& baseline, const GainsRates& rates,
                        const std::vector<FalsifyRound>& falsify_rounds) {
  GainsFile f;
  f.falsify_rounds = falsify_rounds;
  f.spec = spec.name;
  f.gains = *r.gains;
  f.law = f.gains.law;
  f.eta1 = spec.eta1;
  f.eta2 = spec.eta2;
  f.eta3 = spec.eta3;
  if (FindLaw(f.law)->paper_bounds_apply) f.bounds = Analyze(spec, f.gains);
  if (setup.deployment) {
    f.certificate = CertifyCandidate(setup.problem, f.gains, *setup.deployment);
    f.certificate_rate_hz = setup.deployment->sample_rate_hz;
    f.q_error = spec.q_error;
    f.qdot_error = spec.qdot_error;
  }
  for (const Verification& v : r.verification) {
    for (const ScenarioOutcome& s : v.evaluation.scenarios)
      f.verification.push_back({s, v.options.dt});
  }
  const Evaluation& final_eval = r.verification.front().evaluation;
  for (size_t i = 0; i < final_eval.constraints.size(); ++i) {
    f.margins_left.emplace_back(final_eval.constraint_names[i], -final_eval.constraints[i]);
  }
  f.objective_name = setup.problem.weights.Name();
  f.objective = final_eval.objective;
  f.stages = r.stages;
  f.evaluations = r.evaluations;
  f.ceres_changes = r.ceres_changes;
  f.search_box = r.feasibility.box;
  f.box_shrunk = r.feasibility.shrunk;
  f.seed = setup.options.seed;
  f.tuning = setup.resolved;
  f.version = TSM_VERSION;
  if (baseline) {
    f.baseline = GainsBaseline{baseline->gains, baseline->objective, baseline->feasible, {}};
    if (rates.baseline) f.baseline->min_sample_rate = AnswerOf(*rates.baseline);
  }
  if (rates.tuned) f.min_sample_rate = AnswerOf(*rates.tuned);
  return f;
}

}  // namespace tsm
