#include "tsm/tune/pareto_tuner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tsm/common/format.h"
#include "tsm/design/robustness_bounds.h"
#include "tsm/sim/measurement_bounds.h"
#include "tsm/tune/candidate_certificate.h"
#include "tsm/tune/search_problem.h"

namespace tsm {
namespace {

// A violation that is not finite (a failed run) counts this much.
constexpr double kFailedViolation = 1e6;

double Violation(const Evaluation& e) {
  double v = 0.0;
  for (double c : e.constraints) v += std::isfinite(c) ? std::max(0.0, c) : kFailedViolation;
  return !e.feasible && v == 0.0 ? kFailedViolation : v;  // e.g. a non-finite objective
}

// max over joints of eq. (42) at the gains: the continuous-time guarantee.
double ContinuousQErrorBound(const TuningProblem& p, const Gains& g) {
  double worst = 0.0;
  for (int j = 0; j < p.dof(); ++j) {
    const JointDesign d{p.d_bar(j), g.Get("k1")(j), g.Get("k2")(j), g.Get("rho")(j), g.beta(j),
                        g.gamma(j), p.eta1(j),      p.eta2(j),      p.eta3(j)};
    worst = std::max(worst, ComputeRobustnessBounds(d).q_error_bound);
  }
  return worst;
}

// max over joints of what the law guarantees at `implementation`: the
// certified bound of the sampled law (docs/sampled_certificate.md), the
// penalty without a certificate, eq. (42) for the continuous-time law.
double QErrorBound(const TuningProblem& p, const Gains& g, const SimulationOptions& implementation,
                   const QErrorCertificate& how) {
  const std::optional<ArmCertificate> c =
      CertifyCandidate(p, g, implementation, how.cells, how.refine_coupling);
  if (!c) return ContinuousQErrorBound(p, g);
  if (!c->certified()) return kUncertifiedQErrorBound;
  double worst = 0.0;
  for (const JointCertificate& j : c->joints) worst = std::max(worst, j.q_error);
  return std::isfinite(worst) ? worst : kUncertifiedQErrorBound;
}

// The tuning problem seen by NSGA-II: x → gains → objectives, violation.
class TuningObjectives final : public MultiObjectiveProblem {
 public:
  TuningObjectives(const TuningProblem& problem, const Parameterization& param,
                   const ParetoTuningOptions& pareto)
      : problem_(problem), param_(param), pareto_(pareto) {}
  int dimension() const override { return param_.size(); }
  int num_objectives() const override { return static_cast<int>(pareto_.objectives.size()); }
  ObjectiveValues Evaluate(const std::vector<double>& x) const override {
    const Gains g = param_.ToGains(x);
    const Evaluation e = problem_.Evaluate(g);
    const double violation = Violation(e);
    // An infeasible candidate's objectives are the penalty (RunNsga2): not
    // measured, which spares its certificate and rate search.
    if (violation > 0.0) return {std::vector<double>(pareto_.objectives.size(), 0.0), violation};
    return {
        ObjectiveValuesOf(problem_, g, e, pareto_, problem_.simulation, pareto_.search_certificate),
        violation};
  }

 private:
  const TuningProblem& problem_;  ///< without a pool: candidates run in parallel instead
  const Parameterization& param_;
  const ParetoTuningOptions& pareto_;
};

// Verifies the search's front; keeps what passes both steps and stays non-dominated.
void VerifyFront(const TuningProblem& problem, const TuningOptions& o,
                 const ParetoTuningOptions& pareto, const Parameterization& param,
                 const ParetoResult& found, ParetoTuningResult& r) {
  std::vector<FrontPoint> passed;
  for (const ParetoPoint& p : found.front) {
    FrontPoint f{param.ToGains(p.x), {}, {}};
    bool ok = true;
    for (const SimulationOptions* opt : {&o.verify, &o.verify_fine}) {
      f.verification.push_back({*opt, problem.Evaluate(f.gains, opt)});
      ok = ok && f.verification.back().evaluation.feasible;
    }
    if (!ok) {
      ++r.failed_verification;
      continue;
    }
    f.objectives =
        ObjectiveValuesOf(problem, f.gains, f.verification.front().evaluation, pareto, o.verify);
    passed.push_back(std::move(f));
  }
  std::vector<std::vector<double>> values;
  for (const FrontPoint& f : passed) values.push_back(f.objectives);
  for (size_t i : NonDominated(values)) r.front.push_back(passed[i]);
  r.dominated_after_verification = static_cast<int>(passed.size() - r.front.size());
  std::stable_sort(r.front.begin(), r.front.end(), [](const FrontPoint& a, const FrontPoint& b) {
    return a.objectives < b.objectives;
  });
}

}  // namespace

std::string Definition(Metric m, const SimulationOptions& implementation) {
  if (m == Metric::kQErrorBound) {
    if (implementation.implementation != Implementation::kSampled)
      return "the guaranteed |q~| of eq. (42) (continuous-time law), the worst joint";
    return "the certified |q~| bound of the sampled law at " +
           FormatShort(implementation.sample_rate_hz) +
           " Hz (docs/sampled_certificate.md), the worst joint; " +
           FormatShort(kUncertifiedQErrorBound) + " without a certificate";
  }
  if (m == Metric::kMinSampleRate) {
    return "the lowest sample rate meeting every spec (tsm-tune rates, 100 Hz to 10 kHz); " +
           FormatShort(kNoSampleRateHz) + " when none does";
  }
  return std::string(Info(m).definition);
}

std::string QErrorBoundUnavailable(const LawDescriptor& law,
                                   const SimulationOptions& implementation, int dof) {
  if (implementation.implementation == Implementation::kSampled) {
    const std::string why = ErrorBoundsOf(implementation, dof).reason;
    if (why.empty()) return "";
    return "q_error_bound (the certified bound of the sampled law) has no certificate here: " + why;
  }
  if (law.paper_bounds_apply) return "";
  return "q_error_bound of a continuous implementation is eq. (42), which needs a law the "
         "paper's bounds cover (continuous_tsm); a sampled implementation is certified for "
         "any law (docs/sampled_certificate.md)";
}

std::vector<double> ObjectiveValuesOf(const TuningProblem& problem, const Gains& gains,
                                      const Evaluation& e, const ParetoTuningOptions& pareto,
                                      const SimulationOptions& implementation,
                                      const QErrorCertificate& certificate) {
  const double horizon = implementation.horizon;
  std::vector<JointMetrics> all;
  for (const ScenarioOutcome& s : e.scenarios)
    all.insert(all.end(), s.joints.begin(), s.joints.end());
  std::vector<double> out;
  for (Metric m : pareto.objectives) {
    if (m == Metric::kQErrorBound) {
      out.push_back(QErrorBound(problem, gains, implementation, certificate));
      continue;
    }
    if (m == Metric::kMinSampleRate) {
      if (!pareto.min_sample_rate)
        throw std::logic_error("min_sample_rate needs its RateObjective");
      out.push_back(pareto.min_sample_rate(problem, gains));
      continue;
    }
    out.push_back(WorstOf(m, all, horizon));
  }
  return out;
}

ParetoTuningResult TunePareto(const TuningProblem& problem, const TuningOptions& o,
                              const ParetoTuningOptions& pareto) {
  ParetoTuningResult r;
  r.feasibility = FeasibleBox(problem, o.box, o.verify_fine);
  if (!r.feasibility.feasible) {
    r.status = TuningStatus::kAnalyticallyInfeasible;
    r.message = r.feasibility.reason;
    return r;
  }
  const Parameterization param = MakeParameterization(problem, o, r.feasibility.box);
  TuningProblem search = SearchProblem(problem);
  ParetoOptions po;
  po.population = pareto.population;
  po.generations = pareto.generations;
  po.seed = o.seed;
  po.pool = search.pool;
  search.pool.reset();  // the pool runs candidates, each scenario on its caller
  po.stop = o.stop;
  po.progress = o.progress;
  if (o.start) po.start = param.FromGains(*o.start);
  const TuningObjectives objectives(search, param, pareto);
  const ParetoResult found = RunNsga2(objectives, po);
  r.evaluations = found.evaluations;
  r.generations = found.generations;
  r.found = static_cast<int>(found.front.size());
  if (found.interrupted) {
    r.status = TuningStatus::kInterrupted;
    r.message = "interrupted after " + std::to_string(found.generations) + " generations";
    return r;
  }
  VerifyFront(problem, o, pareto, param, found, r);
  r.status = r.front.empty() ? TuningStatus::kNoFeasibleCandidate : TuningStatus::kOk;
  if (r.front.empty()) {
    r.message = "no point of the final front meets every constraint at both verification steps (" +
                std::to_string(r.found) + " found, " + std::to_string(r.failed_verification) +
                " failed the verification); raise the budget or relax the specs";
  }
  return r;
}

}  // namespace tsm
