#include "tsm/tune/pareto_search.h"

#include <algorithm>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include "tsm/common/error.h"

namespace tsm {
namespace {

// NSGA-II's operators: pagmo's defaults, but a mutation rate of 1/m.
constexpr double kCrossover = 0.95, kEtaC = 10.0, kEtaM = 50.0;

pagmo::vector_double Penalised(const ObjectiveValues& v) {
  if (v.feasible()) return v.objectives;
  return pagmo::vector_double(v.objectives.size(), kInfeasibleObjective + v.violation);
}

// The problem as a pagmo user-defined problem whose batches run on the pool.
struct Udp {
  const MultiObjectiveProblem* problem = nullptr;
  ThreadPool* pool = nullptr;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return Penalised(problem->Evaluate(x));
  }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& xs) const {
    const size_t m = static_cast<size_t>(problem->dimension());
    const size_t k = static_cast<size_t>(problem->num_objectives());
    const size_t n = xs.size() / m;
    pagmo::vector_double out(n * k);
    auto one = [&](size_t i) {
      const std::vector<double> x(xs.begin() + i * m, xs.begin() + (i + 1) * m);
      const pagmo::vector_double f = fitness(x);
      std::copy(f.begin(), f.end(), out.begin() + i * k);
    };
    ForEachOn(pool, n, one);
    return out;
  }
  pagmo::vector_double::size_type get_nobj() const {
    return static_cast<pagmo::vector_double::size_type>(problem->num_objectives());
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const size_t m = static_cast<size_t>(problem->dimension());
    return {pagmo::vector_double(m, 0.0), pagmo::vector_double(m, 1.0)};
  }
};

}  // namespace

std::vector<size_t> NonDominated(const std::vector<std::vector<double>>& objectives) {
  std::vector<size_t> out;
  for (size_t i = 0; i < objectives.size(); ++i) {
    bool kept = true;
    for (size_t j = 0; j < objectives.size() && kept; ++j) {
      if (j == i) continue;
      // Dominated, or an equal point that comes first.
      kept = !pagmo::pareto_dominance(objectives[j], objectives[i]) &&
             !(j < i && objectives[j] == objectives[i]);
    }
    if (kept) out.push_back(i);
  }
  return out;
}

ParetoResult RunNsga2(const MultiObjectiveProblem& problem, const ParetoOptions& o) {
  if (o.population < 8 || o.population % 4 != 0) {
    throw InvalidArgument("population", "expected a multiple of 4, at least 8, found " +
                                            std::to_string(o.population));
  }
  const pagmo::problem prob(Udp{&problem, o.pool.get()});
  const pagmo::bfe batch{pagmo::member_bfe{}};
  const unsigned seed = static_cast<unsigned>(o.seed);
  pagmo::population pop(prob, batch, static_cast<pagmo::population::size_type>(o.population), seed);
  if (!o.start.empty()) pop.set_x(0, o.start);
  pagmo::nsga2 nsga(1u, kCrossover, kEtaC, 1.0 / problem.dimension(), kEtaM, seed);
  nsga.set_bfe(batch);
  const pagmo::algorithm algo(nsga);
  ParetoResult r;
  const int planned = o.population * (o.generations + 1) + (o.start.empty() ? 0 : 1);
  for (; r.generations < o.generations; ++r.generations) {
    if (o.Stopped()) {
      r.interrupted = true;
      break;
    }
    pop = algo.evolve(pop);
    if (o.progress) {
      o.progress(static_cast<int>(pop.get_problem().get_fevals()), planned);
    }
  }
  r.evaluations = static_cast<int>(pop.get_problem().get_fevals());
  std::vector<std::vector<double>> f;
  std::vector<size_t> feasible;
  for (size_t i = 0; i < pop.size(); ++i) {
    if (pop.get_f()[i][0] >= kInfeasibleObjective) continue;
    feasible.push_back(i);
    f.push_back(pop.get_f()[i]);
  }
  for (size_t k : NonDominated(f)) {
    const size_t i = feasible[k];
    r.front.push_back({pop.get_x()[i], {pop.get_f()[i], 0.0}});
  }
  std::stable_sort(r.front.begin(), r.front.end(), [](const ParetoPoint& a, const ParetoPoint& b) {
    return a.value.objectives < b.value.objectives;
  });
  return r;
}

}  // namespace tsm
