#include "tsm/tune/tuner.h"

#include <cstdio>

#include "tsm/common/format.h"
#include "tsm/reference/tabulated_reference.h"
#include "tsm/sim/simulator.h"
#include "tsm/tune/ceres_stage.h"
#include "tsm/tune/evaluator.h"
#include "tsm/tune/evolution_stage.h"
#include "tsm/tune/nlopt_stages.h"

namespace tsm {
namespace {

// The polish's first COBYLA step (of the unit box): it starts at an optimum
// of a nearby problem.
constexpr double kPolishStep = 0.02;
// How much tighter the search holds the simulated limits than the
// verification (SearchProblem).
constexpr double kSearchMargin = 1e-3;
// Evaluations the polish's evaluator allows beyond its stage's budget.
constexpr int kPolishSlack = 10;

using Candidates = std::vector<std::pair<std::vector<double>, Evaluation>>;

// Verifies `candidates` in order; the first that meets every constraint at
// both verification steps wins.
bool Verify(const TuningProblem& problem, const TuningOptions& o, const Candidates& candidates,
            TuningResult& r) {
  for (const auto& [x, e] : candidates) {
    std::vector<Verification> v;
    bool ok = true;
    for (const SimulationOptions* opt : {&o.verify, &o.verify_fine}) {
      v.push_back({*opt, problem.Evaluate(e.gains, opt)});
      ok = ok && v.back().evaluation.feasible;
    }
    r.verification = v;
    r.best = e;
    if (ok) {
      r.gains = e.gains;
      return true;
    }
  }
  return false;
}

std::string Fmt(double v) { return FormatShort(v); }

// "k2: 5.1 -> 4.8" for every parameter of x that changed (at 6 digits).
std::vector<std::string> DescribeChanges(const Parameterization& param,
                                         const std::vector<double>& from,
                                         const std::vector<double>& to) {
  std::vector<std::string> out;
  const Gains a = param.ToGains(from), b = param.ToGains(to);
  for (int i = 0; i < param.size(); ++i) {
    const std::string va = Fmt(param.Value(a, i)), vb = Fmt(param.Value(b, i));
    if (va != vb) out.push_back(param.Name(i) + ": " + va + " -> " + vb);
  }
  return out;
}

// The problem the stages search: `problem` with its reference tabulated at
// the instants of the search's simulations (the same for every candidate
// and scenario), which changes no result, and its simulated limits (settle
// deadline, peak torque, chattering budget) kSearchMargin tighter: an
// optimum sits on such a limit, which the verification's two steps place a
// little differently.
TuningProblem SearchProblem(const TuningProblem& problem) {
  TuningProblem search = problem;
  AccuracySpecs& specs = search.specs;
  if (specs.settle_deadline) *specs.settle_deadline *= 1.0 - kSearchMargin;
  if (specs.peak_torque_limit) *specs.peak_torque_limit *= 1.0 - kSearchMargin;
  if (specs.chattering_budget) *specs.chattering_budget *= 1.0 - kSearchMargin;
  const TimeGrid grid = ReferenceInstants(problem.simulation);
  if (!grid.instants.empty()) {
    search.reference =
        std::make_shared<const TabulatedReference>(problem.reference, grid.instants, grid.spacing);
  }
  return search;
}

Parameterization MakeParameterization(const TuningProblem& problem, const TuningOptions& o,
                                      const SearchBox& box) {
  if (!o.bound_coordinates || !problem.HasAnalyticBounds()) {
    return Parameterization(*problem.law, box, problem.dof(), o.shared_gains);
  }
  std::vector<JointBoundData> bounds;
  for (int j = 0; j < problem.dof(); ++j) {
    bounds.push_back({problem.d_bar(j), problem.eta1(j), problem.eta2(j), problem.eta3(j),
                      problem.specs.q_error(j), problem.specs.qdot_error(j)});
  }
  return Parameterization(*problem.law, box, problem.dof(), o.shared_gains, std::move(bounds));
}

// COBYLA at the verification step from the search's best `x`, on full runs
// with a small first step; its best candidates go before the search's.
void Polish(const TuningProblem& problem, const TuningOptions& o, const Parameterization& param,
            const Evaluator& search, std::vector<double>& x, TuningResult& r,
            Candidates& candidates) {
  TuningProblem fine = problem;
  fine.simulation = o.verify;
  const TuningProblem polish_problem = SearchProblem(fine);
  double spent = 0.0;
  for (const StageReport& s : r.stages) spent += s.seconds;
  TuningEvaluator ev(polish_problem, param, o.polish_evaluations + kPolishSlack,
                     std::max(0.0, o.time_budget_s - spent));
  ev.set_stop(o.stop);
  if (o.progress) {
    const int before = search.evaluations(), cap = search.max_evaluations();
    ev.set_progress([&o, before, cap](int n, int max) { o.progress(before + n, cap + max); });
  }
  r.stages.push_back(RunNloptLocal(ev, x, o.polish_evaluations, "polish", kPolishStep));
  r.evaluations += ev.evaluations();
  candidates.insert(candidates.begin(), ev.best().begin(), ev.best().end());
}

}  // namespace

std::string ToString(GlobalMethod m) {
  switch (m) {
    case GlobalMethod::kIsres:
      return "isres";
    case GlobalMethod::kCmaes:
      return "cmaes";
    case GlobalMethod::kXnes:
      return "xnes";
  }
  return "unknown";
}

namespace {
constexpr GlobalMethod kGlobalMethods[] = {GlobalMethod::kIsres, GlobalMethod::kCmaes,
                                           GlobalMethod::kXnes};
}  // namespace

std::optional<GlobalMethod> ParseGlobalMethod(const std::string& name) {
  for (GlobalMethod m : kGlobalMethods) {
    if (ToString(m) == name) return m;
  }
  return std::nullopt;
}

std::vector<std::string> GlobalMethodNames() {
  std::vector<std::string> names;
  for (GlobalMethod m : kGlobalMethods) names.push_back(ToString(m));
  return names;
}

std::string ToString(TuningStatus status) {
  switch (status) {
    case TuningStatus::kOk:
      return "ok";
    case TuningStatus::kAnalyticallyInfeasible:
      return "analytically_infeasible";
    case TuningStatus::kNoFeasibleCandidate:
      return "no_feasible_candidate";
    case TuningStatus::kVerificationFailed:
      return "verification_failed";
    case TuningStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

TuningResult Tune(const TuningProblem& problem, const TuningOptions& o) {
  TuningResult r;
  if (problem.HasAnalyticBounds()) {
    r.feasibility = CheckAnalyticFeasibility(problem, o.box);
  } else {  // tuned by simulation only
    r.feasibility.feasible = true;
    r.feasibility.box = o.box;
  }
  if (!r.feasibility.feasible) {
    r.status = TuningStatus::kAnalyticallyInfeasible;
    r.message = "no point of the search box can meet the accuracy specs analytically";
    return r;
  }
  const Parameterization param = MakeParameterization(problem, o, r.feasibility.box);
  const TuningProblem search = SearchProblem(problem);
  TuningEvaluator ev(search, param,
                     o.global_evaluations + o.local_evaluations + 40 * o.ceres_iterations + 50,
                     o.time_budget_s);
  std::vector<double> x =
      o.start ? param.FromGains(*o.start) : std::vector<double>(param.size(), 0.5);

  ev.set_cutoff(o.early_stop ? CutoffMode::kLosers : CutoffMode::kNone);
  ev.set_stop(o.stop);
  const int polish_cap = o.polish_evaluations > 0 ? o.polish_evaluations + kPolishSlack : 0;
  if (o.progress) {
    ev.set_progress([&o, polish_cap](int n, int max) { o.progress(n, max + polish_cap); });
  }
  if (o.global_method == GlobalMethod::kIsres) {
    r.stages.push_back(RunNloptGlobal(ev, x, o.global_evaluations, o.seed));
  } else {
    const EvolutionStrategy es = o.global_method == GlobalMethod::kXnes ? EvolutionStrategy::kXnes
                                                                        : EvolutionStrategy::kCmaes;
    r.stages.push_back(RunEvolutionStage(ev, x, o.global_evaluations, o.seed, es, o.population));
  }
  if (!ev.best().empty() && !ev.Stopped()) {
    // Full runs from here: COBYLA models the objective and constraints it
    // is given, and a cut-off run's are bounds, not values; Ceres
    // differentiates.
    ev.set_cutoff(CutoffMode::kNone);
    if (o.local_evaluations > 0) r.stages.push_back(RunNloptLocal(ev, x, o.local_evaluations));
    const std::vector<double> before = x;
    if (o.ceres_iterations > 0 && !ev.Stopped()) {
      r.stages.push_back(RunCeresStage(ev, x, o.ceres_iterations));
      if (r.stages.back().improved) r.ceres_changes = DescribeChanges(param, before, x);
    }
  }
  r.evaluations = ev.evaluations();
  Candidates candidates = ev.best();
  if (o.polish_evaluations > 0 && !candidates.empty() && !ev.Stopped()) {
    x = candidates.front().first;
    Polish(problem, o, param, ev, x, r, candidates);
  }
  if (ev.Stopped()) {
    r.status = TuningStatus::kInterrupted;
    r.message = "interrupted after " + std::to_string(r.evaluations) + " simulated candidates";
    return r;
  }
  const int cap = ev.max_evaluations() + polish_cap;
  if (o.progress) o.progress(cap, cap);  // stages ended early
  if (candidates.empty()) {
    r.status = TuningStatus::kNoFeasibleCandidate;
    r.message = "the search found no gains meeting every constraint on every scenario (" +
                std::to_string(r.evaluations) +
                " simulated candidates); widen the box, relax "
                "the specs or raise the evaluation budget";
    return r;
  }
  if (!Verify(problem, o, candidates, r)) {
    r.status = TuningStatus::kVerificationFailed;
    r.message =
        "the best candidates meet the constraints at the search step but not at the "
        "verification steps";
    return r;
  }
  r.status = TuningStatus::kOk;
  return r;
}

}  // namespace tsm
