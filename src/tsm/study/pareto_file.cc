#include "tsm/study/pareto_file.h"

#include "tsm/control/law_registry.h"
#include "tsm/spec/design_spec.h"

namespace tsm {

ParetoFile MakeParetoFile(const ProblemSpec& spec, const TuningSetup& setup,
                          const ParetoTuningResult& r, const std::optional<Evaluation>& baseline) {
  ParetoFile f;
  f.spec = spec.name;
  f.law = spec.controller.law;
  f.objectives = setup.pareto->objectives;
  for (Metric m : f.objectives) f.definitions.push_back(Definition(m, setup.options.verify));
  f.points = r.front;
  std::vector<Objectives> values;
  for (const FrontPoint& p : r.front) {
    values.push_back(p.objectives);
    f.bounds.push_back(FindLaw(f.law)->paper_bounds_apply
                           ? std::optional<Analysis>(Analyze(spec, p.gains))
                           : std::nullopt);
  }
  f.knee = KneeIndex(values);
  std::vector<Objectives> extra;
  if (baseline) {
    const Objectives b = ObjectiveValuesOf(setup.problem, baseline->gains, *baseline, *setup.pareto,
                                           setup.options.verify);
    f.baseline = ParetoBaseline{baseline->gains, b, baseline->feasible, Dominated(values, b)};
    extra.push_back(b);
  }
  f.reference = ReferencePoint(values, extra);
  f.hypervolume = Hypervolume(values, f.reference);
  f.evaluations = r.evaluations;
  f.generations = r.generations;
  f.found = r.found;
  f.failed_verification = r.failed_verification;
  f.dominated_after_verification = r.dominated_after_verification;
  f.seed = setup.options.seed;
  f.tuning = setup.resolved;
  f.version = TSM_VERSION;
  return f;
}

}  // namespace tsm
