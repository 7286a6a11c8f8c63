#include "tsm/tune/nlopt_stages.h"

#include <algorithm>
#include <chrono>
#include <nlopt.hpp>

namespace tsm {
namespace {

struct Context {
  Evaluator* evaluator;
  const StageScope* scope;
  int max_evaluations = 0;
};

void CheckBudget(Context& c) {
  if (c.scope->Spent(c.max_evaluations)) throw nlopt::forced_stop();
}

double Objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto& c = *static_cast<Context*>(data);
  CheckBudget(c);
  return c.evaluator->Evaluate(x).objective;
}

void Constraints(unsigned m, double* result, unsigned n, const double* x, double* /*grad*/,
                 void* data) {
  auto& c = *static_cast<Context*>(data);
  const Evaluation& e = c.evaluator->Evaluate(std::vector<double>(x, x + n));
  for (unsigned i = 0; i < m; ++i) result[i] = e.constraints[i];
}

std::string ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached";
    case nlopt::XTOL_REACHED:
      return "xtol reached";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation budget reached";
    case nlopt::MAXTIME_REACHED:
      return "time budget reached";
    default:
      return "nlopt result " + std::to_string(static_cast<int>(r));
  }
}

StageReport Run(Evaluator& ev, std::vector<double>& x, int max_evaluations, nlopt::algorithm alg,
                const char* name, const char* alg_name, std::uint64_t seed,
                double initial_step = 0.0) {
  const StageScope scope(ev);
  StageReport r;
  r.name = name;
  r.algorithm = alg_name;
  Context c{&ev, &scope, max_evaluations};
  const unsigned m = static_cast<unsigned>(x.size());
  try {
    nlopt::opt opt(alg, m);
    opt.set_lower_bounds(std::vector<double>(m, 0.0));
    opt.set_upper_bounds(std::vector<double>(m, 1.0));
    opt.set_min_objective(Objective, &c);
    opt.add_inequality_mconstraint(Constraints, &c,
                                   std::vector<double>(ev.num_constraints(), 1e-9));
    opt.set_maxeval(4 * max_evaluations + 50);  // skipped (analytic) points are cheap
    if (alg == nlopt::GN_ISRES) {
      nlopt::srand(seed);
      opt.set_population(std::max(16u, 4 * m + 8));
    } else {
      opt.set_initial_step(std::vector<double>(m, initial_step));
      opt.set_xtol_rel(1e-4);
    }
    double f = 0.0;
    r.termination = ResultName(opt.optimize(x, f));
  } catch (const nlopt::forced_stop&) {
    r.termination = "stopped: evaluation or time budget exhausted";
  } catch (const nlopt::roundoff_limited&) {
    r.termination = "roundoff-limited (the optimiser could not make further progress)";
  } catch (const std::invalid_argument& e) {
    r.termination = std::string("invalid arguments: ") + e.what();
  } catch (const std::exception& e) {
    r.termination = std::string("failure: ") + e.what();
  }
  scope.Finish(r, x);
  return r;
}

}  // namespace

StageReport RunNloptGlobal(Evaluator& evaluator, std::vector<double>& x, int max_evaluations,
                           std::uint64_t seed) {
  return Run(evaluator, x, max_evaluations, nlopt::GN_ISRES, "nlopt-global", "GN_ISRES", seed);
}

StageReport RunNloptLocal(Evaluator& evaluator, std::vector<double>& x, int max_evaluations,
                          const char* name, double initial_step) {
  return Run(evaluator, x, max_evaluations, nlopt::LN_COBYLA, name, "LN_COBYLA", 0, initial_step);
}

}  // namespace tsm
