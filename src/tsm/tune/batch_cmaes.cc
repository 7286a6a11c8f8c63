#include "tsm/tune/batch_cmaes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>

#include "tsm/common/random.h"

namespace tsm {
namespace {

// A run has converged once its steps are below 0.01 % of the box.
constexpr double kXtol = 1e-4;
constexpr double kFtol = 1e-12;
// The most points evaluated between two looks at the stop flag.
constexpr std::size_t kMaxBatch = 64;

// What the pagmo problem answers: while drawing, it records the points and
// answers 0; else the batch's values.
struct Oracle {
  bool drawing = false;
  std::vector<std::vector<double>> drawn;
  std::map<std::vector<double>, double> values;
};

struct Udp {
  Oracle* oracle = nullptr;
  unsigned dimension = 1;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (oracle->drawing) {
      oracle->drawn.push_back(x);
      return {0.0};
    }
    const auto it = oracle->values.find(x);
    if (it == oracle->values.end()) throw std::logic_error("batch CMA-ES: a point not drawn");
    return {it->second};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
};

class Search {
 public:
  Search(int m, const BatchObjective& f, const BatchSearchOptions& o) : m_(m), f_(f), o_(o) {}

  bool Spent() const { return static_cast<int>(r_.values.size()) >= o_.budget || o_.Stopped(); }
  int Left() const { return o_.budget - static_cast<int>(r_.values.size()); }

  // Evaluates up to Left() of `xs` in batches of at most kMaxBatch (the stop
  // is read between them); returns how many.
  std::size_t Evaluate(const std::vector<std::vector<double>>& xs) {
    std::size_t done = 0;
    while (done < xs.size() && Left() > 0 && !o_.Stopped()) {
      const std::size_t count =
          std::min({xs.size() - done, kMaxBatch, static_cast<std::size_t>(Left())});
      const std::vector<std::vector<double>> batch(xs.begin() + done, xs.begin() + done + count);
      const std::vector<double> v = f_(batch);
      if (v.size() != count) throw std::logic_error("batch objective: one value per point");
      r_.xs.insert(r_.xs.end(), batch.begin(), batch.end());
      r_.values.insert(r_.values.end(), v.begin(), v.end());
      done += count;
      if (o_.progress) o_.progress(static_cast<int>(r_.values.size()), o_.budget);
    }
    return done;
  }

  std::vector<std::vector<double>> Uniform(int count, std::uint64_t stream) const {
    Rng rng(o_.seed, stream);
    std::vector<std::vector<double>> xs(count, std::vector<double>(m_));
    for (auto& x : xs)
      for (double& xi : x) xi = rng.Uniform();
    return xs;
  }

  // One CMA-ES run from `start` (indices into the evaluations); false when
  // the budget or the stop ended it.
  bool Run(const std::vector<std::size_t>& start, unsigned seed) {
    const pagmo::problem problem(Udp{&oracle_, static_cast<unsigned>(m_)});
    pagmo::population pop(problem, 0u, seed);
    for (std::size_t i : start) pop.push_back(r_.xs[i], {r_.values[i]});
    pagmo::algorithm algo(
        pagmo::cmaes(1u, -1, -1, -1, -1, o_.sigma0, kFtol, kXtol, true, true, seed));
    while (!Spent()) {
      oracle_.drawing = true;
      oracle_.drawn.clear();
      pagmo::algorithm copy = algo;
      copy.evolve(pop);
      oracle_.drawing = false;
      if (oracle_.drawn.empty()) return true;  // converged: restart
      const std::vector<std::vector<double>> drawn = oracle_.drawn;
      const std::size_t first = r_.values.size();
      if (Evaluate(drawn) < drawn.size()) return false;
      oracle_.values.clear();
      for (std::size_t i = 0; i < drawn.size(); ++i)
        oracle_.values.emplace(drawn[i], r_.values[first + i]);
      pop = algo.evolve(pop);
    }
    return false;
  }

  BatchSearchResult Go() {
    const unsigned lambda0 = 4 + static_cast<unsigned>(std::floor(3.0 * std::log(m_)));
    r_.first_population = static_cast<int>(std::max(5u, lambda0));
    Evaluate(Uniform(std::max(o_.warm_start, r_.first_population), 0));
    // The first run starts from the best of the warm start.
    std::vector<std::size_t> order(r_.values.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return r_.values[a] < r_.values[b]; });
    order.resize(std::min<std::size_t>(order.size(), r_.first_population));
    unsigned lambda = r_.first_population;
    for (int run = 0; order.size() >= 5 && Run(order, RunSeed(run)); ++run) {
      lambda *= 2;
      ++r_.restarts;
      const std::size_t first = r_.values.size();
      Evaluate(Uniform(static_cast<int>(lambda), 1 + run));
      order.resize(r_.values.size() - first);
      std::iota(order.begin(), order.end(), first);
    }
    r_.interrupted = o_.Stopped();
    return std::move(r_);
  }

 private:
  unsigned RunSeed(int run) const { return static_cast<unsigned>(o_.seed + 7919u * run); }

  int m_;
  const BatchObjective& f_;
  const BatchSearchOptions& o_;
  Oracle oracle_;
  BatchSearchResult r_;
};

}  // namespace

std::size_t BatchSearchResult::best() const {
  return static_cast<std::size_t>(std::min_element(values.begin(), values.end()) - values.begin());
}

BatchSearchResult MinimizeWithCmaes(int dimension, const BatchObjective& f,
                                    const BatchSearchOptions& options) {
  if (dimension < 1) throw std::invalid_argument("batch CMA-ES: dimension >= 1");
  return Search(dimension, f, options).Go();
}

}  // namespace tsm
