#include "tsm/tune/tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "tsm/common/format.h"
#include "tsm/reference/tabulated_reference.h"
#include "tsm/sim/simulator.h"
#include "tsm/tune/ceres_stage.h"
#include "tsm/tune/evaluator.h"
#include "tsm/tune/evolution_stage.h"
#include "tsm/tune/nlopt_stages.h"
#include "tsm/tune/search_problem.h"

namespace tsm {
namespace {

// The polish's first COBYLA step (of the unit box): it starts at an optimum
// of a nearby problem.
constexpr double kPolishStep = 0.02;
// The violated constraints a failed search names.
constexpr size_t kWhyConstraints = 3;
// Evaluations the polish's evaluator allows beyond its stage's budget.
constexpr int kPolishSlack = 10;
// COBYLA's first step in a local search (of the unit box); restarts
// alternate between it and twice it.
constexpr double kLocalStep = 0.05;
// The relative step at which a local COBYLA run ends: below it the search
// step's roughness (about 0.2 % of the objective on the paper task) steers
// the trust region, and a restart spends the budget better.
constexpr double kLocalXtol = 1e-2;
// Seed stride between independent starts.
constexpr std::uint64_t kStartSeedStride = 7919;

using Candidates = std::vector<std::pair<std::vector<double>, Evaluation>>;

// The evaluation of point `x` in `at_spec`, if it has one.
const Evaluation* Find(const Candidates& at_spec, const std::vector<double>& x) {
  for (const auto& [cx, e] : at_spec) {
    if (cx == x) return &e;
  }
  return nullptr;
}

// Verifies `candidates` in order; the first that meets every constraint at
// both verification steps wins. `at_spec` holds evaluations at the first
// verification step already made (SelectAtSpecStep).
bool Verify(const TuningProblem& problem, const TuningOptions& o, const Candidates& candidates,
            const Candidates& at_spec, TuningResult& r) {
  for (const auto& [x, e] : candidates) {
    std::vector<Verification> v;
    bool ok = true;
    for (const SimulationOptions* opt : {&o.verify, &o.verify_fine}) {
      const Evaluation* known = opt == &o.verify ? Find(at_spec, x) : nullptr;
      v.push_back({*opt, known ? *known : problem.Evaluate(e.gains, opt)});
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

// Ctrl-C and the progress bar: `ev`'s candidates count from `offset` of `total`.
void AttachControls(Evaluator& ev, const TuningOptions& o, int offset, int total) {
  ev.set_stop(o.stop);
  if (o.progress)
    ev.set_progress([&o, offset, total](int n, int) { o.progress(offset + n, total); });
}

// Adds `more` to the best candidates `pool` (best first, one entry per
// point, at most Evaluator::kKeep; ties keep their order).
void MergeBest(Candidates& pool, const Candidates& more) {
  for (const auto& c : more) {
    const bool seen =
        std::any_of(pool.begin(), pool.end(), [&c](const auto& p) { return p.first == c.first; });
    if (!seen) pool.push_back(c);
  }
  std::stable_sort(pool.begin(), pool.end(), [](const auto& a, const auto& b) {
    return a.second.objective < b.second.objective;
  });
  if (pool.size() > Evaluator::kKeep) pool.resize(Evaluator::kKeep);
}

StageReport GlobalSearch(Evaluator& ev, std::vector<double>& x, int budget, std::uint64_t seed,
                         const TuningOptions& o) {
  if (o.global_method == GlobalMethod::kIsres) return RunNloptGlobal(ev, x, budget, seed);
  const EvolutionStrategy es =
      o.global_method == GlobalMethod::kXnes ? EvolutionStrategy::kXnes : EvolutionStrategy::kCmaes;
  return RunEvolutionStage(ev, x, budget, seed, es, o.population);
}

// COBYLA on full runs from `x` until `budget` candidates are spent,
// restarted from the best point while more than a first model's worth is left.
void LocalSearch(Evaluator& ev, std::vector<double>& x, int budget, TuningResult& r) {
  ev.set_cutoff(CutoffMode::kNone);  // COBYLA models values, not a cut-off run's bounds
  int left = budget;
  for (int k = 0; left > (k == 0 ? 0 : ev.dimension() + 2) && !ev.Exhausted(); ++k) {
    const double step = k % 2 ? 2.0 * kLocalStep : kLocalStep;
    r.stages.push_back(RunNloptLocal(ev, x, left, "nlopt-local", step, kLocalXtol));
    if (r.stages.back().evaluations == 0) break;
    left -= r.stages.back().evaluations;
  }
}

// Simulated-candidate budgets of one Tune() call.
struct Budgets {
  int start_local;  ///< COBYLA after each start's global search (several starts only)
  int final_local;  ///< COBYLA from the best of all starts
  int final_cap;    ///< the final evaluator's cap (COBYLA, Ceres, slack)
  int polish_cap;
  int select_cap;  ///< candidates simulated at the spec's step (spec_step_selection)
  int total;       ///< what the progress bar counts to
};

Budgets MakeBudgets(const TuningOptions& o, int m) {
  Budgets b;
  b.start_local = o.starts > 1 ? o.local_evaluations / (2 * o.starts) : 0;
  b.final_local = o.local_evaluations - o.starts * b.start_local;
  b.final_cap = b.final_local + CeresStageBudget(o.ceres_iterations, m) + 10;
  b.polish_cap = o.polish_evaluations > 0 ? o.polish_evaluations + kPolishSlack : 0;
  b.select_cap = o.spec_step_selection ? static_cast<int>(Evaluator::kKeep) + 1 : 0;
  b.total =
      o.global_evaluations + o.starts * b.start_local + b.final_cap + b.polish_cap + b.select_cap;
  return b;
}

// The wall-clock budget left of TuningOptions::time_budget_s.
class Deadline {
 public:
  explicit Deadline(double budget_s) : budget_s_(budget_s), t0_(std::chrono::steady_clock::now()) {}
  double SecondsLeft() const {
    const double spent =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    return std::max(0.0, budget_s_ - spent);
  }

 private:
  double budget_s_;
  std::chrono::steady_clock::time_point t0_;
};

bool StopRequested(const TuningOptions& o) { return o.Stopped(); }

void KeepClosest(TuningResult& r, const Evaluator& ev) {
  if (ev.closest() && (!r.closest || RankValue(*ev.closest()) < RankValue(*r.closest))) {
    r.closest = ev.closest();
  }
}

// "settle_time_qdot[0] 41 % over, ..." for the violated constraints of `e`,
// largest first (at most kWhyConstraints).
std::string Violations(const Evaluation& e) {
  std::vector<std::pair<double, std::string>> v;
  for (size_t i = 0; i < e.constraints.size(); ++i) {
    if (!(e.constraints[i] <= 0.0)) v.push_back({e.constraints[i], e.constraint_names[i]});
  }
  std::stable_sort(v.begin(), v.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out;
  for (size_t i = 0; i < v.size() && i < kWhyConstraints; ++i) {
    char pct[32];
    std::snprintf(pct, sizeof pct, "%.3g %%", 100.0 * v[i].first);
    out += (i ? ", " : "") + v[i].second + " " + (std::isfinite(v[i].first) ? pct : "failed") +
           (std::isfinite(v[i].first) ? " over" : "");
  }
  return out;
}

// Stages 2 and 3 once per start (tuning.starts), each on its own evaluator
// (its own losers' cut-off and best); the best candidates of all starts.
Candidates RunStarts(const TuningProblem& search, const Parameterization& param,
                     const TuningOptions& o, const Budgets& b, const std::vector<double>& x0,
                     const Deadline& deadline, TuningResult& r) {
  Candidates candidates;
  for (int k = 0; k < o.starts && !StopRequested(o); ++k) {
    const int share = o.global_evaluations / o.starts + (k < o.global_evaluations % o.starts);
    TuningEvaluator ev(search, param, share + b.start_local + 10, deadline.SecondsLeft());
    AttachControls(ev, o, r.evaluations, b.total);
    ev.set_cutoff(o.early_stop ? CutoffMode::kLosers : CutoffMode::kNone);
    std::vector<double> x = x0;
    r.stages.push_back(GlobalSearch(ev, x, share, o.seed + kStartSeedStride * k, o));
    if (b.start_local > 0 && !ev.best().empty()) LocalSearch(ev, x, b.start_local, r);
    r.evaluations += ev.evaluations();
    MergeBest(candidates, ev.best());
    KeepClosest(r, ev);
  }
  return candidates;
}

// The rest of stage 3 and stage 4 from the first candidate; their best
// candidates.
Candidates ContinueBest(const TuningProblem& search, const Parameterization& param,
                        const TuningOptions& o, const Budgets& b, const Deadline& deadline,
                        TuningResult& r, const Candidates& candidates) {
  TuningEvaluator ev(search, param, b.final_cap, deadline.SecondsLeft());
  AttachControls(ev, o, r.evaluations, b.total);
  std::vector<double> x = candidates.front().first;
  LocalSearch(ev, x, b.final_local, r);
  const std::vector<double> before = x;
  if (o.ceres_iterations > 0 && !ev.Exhausted()) {
    r.stages.push_back(RunCeresStage(ev, x, o.ceres_iterations));
    if (r.stages.back().improved) r.ceres_changes = DescribeChanges(param, before, x);
  }
  r.evaluations += ev.evaluations();
  return ev.best();
}

// tuning.spec_step_selection: the first `count` of `candidates` simulated at
// the spec's own step (the first verification step, the spec's own limits)
// and ordered by RankValue there (feasible by objective first); the rest
// follow in their order. The evaluations go to `at_spec`. The search step
// ranks gains only as far as it resolves their objective: on the planar task
// a local search that gained 0.06 % at the search step lost 4 % at the spec's.
StageReport SelectAtSpecStep(const TuningProblem& problem, const TuningOptions& o, size_t count,
                             const Deadline& deadline, int progress_total, Candidates& candidates,
                             Candidates& at_spec, TuningResult& r) {
  const auto t0 = std::chrono::steady_clock::now();
  StageReport s;
  s.name = "selection";
  s.algorithm = "spec step";
  std::vector<std::pair<double, size_t>> order;  // (rank at the spec's step, index)
  for (size_t i = 0; i < std::min(count, candidates.size()); ++i) {
    const Evaluation* e = Find(at_spec, candidates[i].first);
    if (!e) {
      if (StopRequested(o) || !(deadline.SecondsLeft() > 0.0)) break;
      at_spec.emplace_back(candidates[i].first,
                           problem.Evaluate(candidates[i].second.gains, &o.verify));
      e = &at_spec.back().second;
      ++s.evaluations;
      ++r.evaluations;
      if (o.progress) o.progress(r.evaluations, progress_total);
    }
    order.emplace_back(RankValue(*e), i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  Candidates ranked;
  for (const auto& [rank, i] : order) ranked.push_back(candidates[i]);
  ranked.insert(ranked.end(), candidates.begin() + static_cast<std::ptrdiff_t>(order.size()),
                candidates.end());
  candidates = std::move(ranked);
  const Evaluation* best = order.empty() ? nullptr : Find(at_spec, candidates.front().first);
  s.found_feasible = best && best->feasible;
  if (s.found_feasible) s.objective = best->objective;
  s.improved = !order.empty() && order.front().second != 0;  // not the first candidate
  s.termination = "ranked " + std::to_string(order.size()) + " candidates at step " +
                  FormatShort(o.verify.dt) + " s";
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

// tuning.spec_step_selection: the local search's best (of `local`) against
// the best `candidates` of the starts, ranked at the spec's step; the local
// search's other candidates (near its best) follow, for the verification
// only. The answer is then never worse at the spec's step than the local
// search's end, which is what it was without the selection.
StageReport SelectAnswer(const TuningProblem& problem, const TuningOptions& o,
                         const Deadline& deadline, int progress_total, const Candidates& local,
                         Candidates& candidates, Candidates& at_spec, TuningResult& r) {
  Candidates merged{local.front()};
  for (const auto& c : candidates) {
    if (c.first != local.front().first) merged.push_back(c);
  }
  const size_t ranked = merged.size();
  for (size_t i = 1; i < local.size(); ++i) {
    if (!Find(merged, local[i].first)) merged.push_back(local[i]);
  }
  candidates = std::move(merged);
  return SelectAtSpecStep(problem, o, ranked, deadline, progress_total, candidates, at_spec, r);
}

// COBYLA at the verification step from the search's best `x`, on full runs
// with a small first step; its best candidates go before the search's.
void Polish(const TuningProblem& problem, const TuningOptions& o, const Parameterization& param,
            double seconds_left, int progress_offset, int progress_total, std::vector<double>& x,
            TuningResult& r, Candidates& candidates) {
  TuningProblem fine = problem;
  fine.simulation = o.verify;
  const TuningProblem polish_problem = SearchProblem(fine);
  TuningEvaluator ev(polish_problem, param, o.polish_evaluations + kPolishSlack, seconds_left);
  AttachControls(ev, o, progress_offset, progress_total);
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

TuningResult Tune(const TuningProblem& problem, const TuningOptions& o) {
  TuningResult r;
  r.feasibility = FeasibleBox(problem, o.box, o.verify_fine);
  if (!r.feasibility.feasible) {
    r.status = TuningStatus::kAnalyticallyInfeasible;
    r.message = r.feasibility.reason;
    return r;
  }
  const Parameterization param = MakeParameterization(problem, o, r.feasibility.box);
  const TuningProblem search = SearchProblem(problem);
  const Deadline deadline(o.time_budget_s);
  const Budgets b = MakeBudgets(o, param.size());
  const std::vector<double> x0 =
      o.start ? param.FromGains(*o.start) : std::vector<double>(param.size(), 0.5);
  Candidates candidates = RunStarts(search, param, o, b, x0, deadline, r);
  Candidates at_spec;  // evaluations at the spec's step (spec_step_selection)
  if (!candidates.empty() && !StopRequested(o)) {
    const Candidates local = ContinueBest(search, param, o, b, deadline, r, candidates);
    if (!o.spec_step_selection) {
      MergeBest(candidates, local);
    } else if (!local.empty()) {
      r.stages.push_back(
          SelectAnswer(problem, o, deadline, b.total, local, candidates, at_spec, r));
    }
  }
  if (o.polish_evaluations > 0 && !candidates.empty() && !StopRequested(o)) {
    std::vector<double> x = candidates.front().first;
    Polish(problem, o, param, deadline.SecondsLeft(), r.evaluations, b.total, x, r, candidates);
  }
  if (StopRequested(o)) {
    r.status = TuningStatus::kInterrupted;
    r.message = "interrupted after " + std::to_string(r.evaluations) + " simulated candidates";
    return r;
  }
  if (o.progress) o.progress(b.total, b.total);  // stages ended early
  if (candidates.empty()) {
    r.status = TuningStatus::kNoFeasibleCandidate;
    r.message = "the search found no gains meeting every constraint on every scenario (" +
                std::to_string(r.evaluations) +
                " simulated candidates); widen the box, relax "
                "the specs or raise the evaluation budget";
    if (r.closest) {
      r.message += ". The closest candidate violates " + Violations(*r.closest) +
                   (r.closest->cut_off ? " (at least: its runs were stopped early)" : "");
      if (!r.closest->certificate_reason.empty())
        r.message += "; it has no certificate: " + r.closest->certificate_reason;
    }
    return r;
  }
  if (!Verify(problem, o, candidates, at_spec, r)) {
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
