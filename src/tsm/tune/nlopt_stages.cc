#include "tsm/tune/nlopt_stages.h"

#include <chrono>
#include <cmath>
#include <nlopt.hpp>

#include "tsm/common/nlopt_result.h"

namespace tsm {
namespace {

struct Context {
  Evaluator* evaluator;
  const StageScope* scope;
  int max_evaluations = 0;
  // Epigraph form (parts > 0): the last variable u sets t = 2·scale·u,
  // minimised subject to every objective part <= t.
  size_t parts = 0;
  double scale = 1.0;
};

void CheckBudget(Context& c) {
  if (c.scope->Spent(c.max_evaluations)) throw nlopt::forced_stop();
}

double Objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto& c = *static_cast<Context*>(data);
  CheckBudget(c);
  return c.evaluator->Evaluate(x).objective;
}

// Relative violation that stands in for a non-finite value (a failed run, a
// candidate without a certificate): COBYLA refuses infinite constraints.
constexpr double kFailedPart = 1e6;

void CopyFinite(const std::vector<double>& from, double* to) {
  for (double v : from) *to++ = std::isfinite(v) ? v : kFailedPart;
}

void Constraints(unsigned /*m*/, double* result, unsigned n, const double* x, double* /*grad*/,
                 void* data) {
  auto& c = *static_cast<Context*>(data);
  const Evaluation& e = c.evaluator->Evaluate(std::vector<double>(x, x + n));
  CopyFinite(e.constraints, result);  // m of them
}

double EpigraphObjective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  CheckBudget(*static_cast<Context*>(data));
  return x.back();
}

void EpigraphConstraints(unsigned m, double* result, unsigned n, const double* x, double* /*grad*/,
                         void* data) {
  auto& c = *static_cast<Context*>(data);
  const Evaluation& e = c.evaluator->Evaluate(std::vector<double>(x, x + n - 1));
  const size_t nc = e.constraints.size();
  CopyFinite(e.constraints, result);
  const double t = 2.0 * c.scale * x[n - 1];
  for (size_t i = 0; i < c.parts && nc + i < m; ++i) {
    const double v = i < e.objective_parts.size() ? e.objective_parts[i] : e.objective;
    result[nc + i] = std::isfinite(v) ? (v - t) / c.scale : kFailedPart;
  }
}

std::string ResultName(nlopt::result r) { return NloptResultName(static_cast<int>(r)); }

// Epigraph form for a local method when the objective is a maximum of parts
// and `x` is feasible: COBYLA then models each part linearly instead of
// their non-smooth maximum, whose kinks stall it.
void ChooseForm(Evaluator& ev, const std::vector<double>& x, Context& c) {
  const Evaluation& e = ev.Evaluate(x);
  if (!e.feasible || e.objective_parts.empty() || !(e.objective > 0.0)) return;
  c.parts = e.objective_parts.size();
  c.scale = e.objective;
}

StageReport Run(Evaluator& ev, std::vector<double>& x, int max_evaluations, nlopt::algorithm alg,
                const char* name, const char* alg_name, std::uint64_t seed,
                double initial_step = 0.0, double xtol_rel = 0.0) {
  const StageScope scope(ev);
  StageReport r;
  r.name = name;
  r.algorithm = alg_name;
  Context c{&ev, &scope, max_evaluations};
  try {
    if (alg == nlopt::LN_COBYLA) ChooseForm(ev, x, c);
    std::vector<double> v = x;
    if (c.parts > 0) v.push_back(0.5);  // t = the start's objective
    const unsigned m = static_cast<unsigned>(v.size());
    nlopt::opt opt(alg, m);
    opt.set_lower_bounds(std::vector<double>(m, 0.0));
    opt.set_upper_bounds(std::vector<double>(m, 1.0));
    if (c.parts > 0) {
      opt.set_min_objective(EpigraphObjective, &c);
      opt.add_inequality_mconstraint(EpigraphConstraints, &c,
                                     std::vector<double>(ev.num_constraints() + c.parts, 1e-9));
    } else {
      opt.set_min_objective(Objective, &c);
      opt.add_inequality_mconstraint(Constraints, &c,
                                     std::vector<double>(ev.num_constraints(), 1e-9));
    }
    opt.set_maxeval(4 * max_evaluations + 50);  // skipped (analytic) points are cheap
    if (alg == nlopt::GN_ISRES) {
      nlopt::srand(seed);
      opt.set_population(std::max(16u, 4 * m + 8));
    } else {
      opt.set_initial_step(std::vector<double>(m, initial_step));
      opt.set_xtol_rel(xtol_rel);
    }
    double f = 0.0;
    r.termination = ResultName(opt.optimize(v, f));
  } catch (const nlopt::forced_stop&) {
    r.termination = "stopped: evaluation or time budget exhausted";
  } catch (const nlopt::roundoff_limited&) {
    r.termination = "roundoff-limited (the optimiser could not make further progress)";
  } catch (const std::invalid_argument& e) {
    r.termination = std::string("invalid arguments: ") + e.what();
  } catch (const std::exception& e) {
    r.termination = std::string("failure: ") + e.what();
  }
  if (c.parts > 0) r.algorithm += " (epigraph)";
  scope.Finish(r, x);
  return r;
}

}  // namespace

StageReport RunNloptGlobal(Evaluator& evaluator, std::vector<double>& x, int max_evaluations,
                           std::uint64_t seed) {
  return Run(evaluator, x, max_evaluations, nlopt::GN_ISRES, "nlopt-global", "GN_ISRES", seed);
}

StageReport RunNloptLocal(Evaluator& evaluator, std::vector<double>& x, int max_evaluations,
                          const char* name, double initial_step, double xtol_rel) {
  return Run(evaluator, x, max_evaluations, nlopt::LN_COBYLA, name, "LN_COBYLA", 0, initial_step,
             xtol_rel);
}

}  // namespace tsm
