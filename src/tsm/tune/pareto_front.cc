#include "tsm/tune/pareto_front.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <pagmo/utils/hypervolume.hpp>
#include <pagmo/utils/multi_objective.hpp>

namespace tsm {
namespace {

// The margin of the reference point beyond the worst value, as a fraction
// of the range.
constexpr double kReferenceMargin = 0.1;
// A hyperplane whose normal solves the extremes' system worse than this
// (relative residual) does not exist.
constexpr double kPlaneResidual = 1e-9;

}  // namespace

Objectives ReferencePoint(const std::vector<Objectives>& front,
                          const std::vector<Objectives>& extra) {
  const size_t k = front.empty() ? 0 : front.front().size();
  Objectives ref(k);
  for (size_t i = 0; i < k; ++i) {
    double lo = front.front()[i], hi = lo;
    for (const std::vector<Objectives>* set : {&front, &extra}) {
      for (const Objectives& p : *set) {
        lo = std::min(lo, p[i]);
        hi = std::max(hi, p[i]);
      }
    }
    const double range = hi - lo;
    ref[i] = hi + (range > 0.0 ? kReferenceMargin * range : hi != 0.0 ? 0.01 * std::fabs(hi) : 1.0);
  }
  return ref;
}

double Hypervolume(const std::vector<Objectives>& front, const Objectives& reference) {
  if (front.empty()) return 0.0;
  return pagmo::hypervolume(front, /*verify=*/true).compute(reference);
}

size_t KneeIndex(const std::vector<Objectives>& front) {
  const size_t n = front.size();
  if (n < 3) return 0;
  const size_t k = front.front().size();
  Eigen::MatrixXd f(n, k);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < k; ++j) f(i, j) = front[i][j];
  }
  for (size_t j = 0; j < k; ++j) {  // scale to [0, 1]
    const double lo = f.col(j).minCoeff(), range = f.col(j).maxCoeff() - lo;
    if (range > 0.0) {
      f.col(j) = ((f.col(j).array() - lo) / range).matrix();
    } else {
      f.col(j).setZero();
    }
  }
  Eigen::MatrixXd extremes(k, k);
  for (size_t j = 0; j < k; ++j) {
    Eigen::Index best;
    f.col(j).minCoeff(&best);
    extremes.row(j) = f.row(best);
  }
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(k));
  Eigen::VectorXd normal = extremes.fullPivLu().solve(ones);
  const bool plane = normal.allFinite() && (extremes * normal - ones).norm() <= kPlaneResidual;
  if (!plane) normal = ones;
  // Distance to the plane normal·x = 1 on the ideal side (up to |normal|);
  // without a plane, minus the sum of the scaled objectives.
  const Eigen::VectorXd side = ((plane ? 1.0 : 0.0) - (f * normal).array()).matrix();
  Eigen::Index knee;
  side.maxCoeff(&knee);
  return static_cast<size_t>(knee);
}

bool Dominated(const std::vector<Objectives>& front, const Objectives& p) {
  return std::any_of(front.begin(), front.end(),
                     [&](const Objectives& q) { return pagmo::pareto_dominance(q, p); });
}

}  // namespace tsm
