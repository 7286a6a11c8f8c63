#include "tsm/design/sampled_data_estimate.h"

#include <algorithm>
#include <cmath>

namespace tsm {
namespace {

constexpr int kMaxIterations = 500;
constexpr double kRelativeTolerance = 1e-12;
// ē beyond this multiple of d̄ + 1 rad/s² has no fixed point worth reporting.
constexpr double kDivergence = 1e6;
// The grid and difference step of FeedforwardRate [s].
constexpr double kRateGrid = 1e-3, kRateStep = 1e-5;

// 2^(1−α) x^α: the Hölder bound on |sig(a)^α − sig(b)^α| for |a − b| ≤ x.
double Holder(double x, double alpha) { return std::pow(2.0, 1.0 - alpha) * std::pow(x, alpha); }

double DeltaAt(const JointDesign& j, double d) {
  JointDesign at = j;
  at.d_bar = d;
  return ComputeRobustnessBounds(at).delta;  // eq. (33)
}

}  // namespace

SampledDataEstimate EstimateSampledData(const JointDesign& j, const SampledDataInput& in) {
  SampledDataEstimate out;
  const double bg = j.beta * j.gamma, tau = in.input_age;
  double e = 0.0;
  for (out.iterations = 1; out.iterations <= kMaxIterations; ++out.iterations) {
    const double delta = DeltaAt(j, j.d_bar + e);
    const double v = QdotErrorBound(delta, j.beta, j.gamma, j.eta3);  // eq. (41)
    const double reach = j.k1 * delta + j.k2 * std::pow(delta, j.rho);
    const double a = std::pow(v, 2.0 - j.gamma) / bg + reach + j.d_bar + e;
    const double sdot = bg * std::pow(v, j.gamma - 1.0) * (j.d_bar + e + reach);
    const double sigma = tau * sdot + 0.5 * in.quantization;
    const double next = Holder(tau * a, 2.0 - j.gamma) / bg + j.k1 * sigma +
                        j.k2 * Holder(sigma, j.rho) + tau * in.feedforward_rate;
    if (!std::isfinite(next) || next > kDivergence * (j.d_bar + 1.0)) return out;
    const bool settled = std::fabs(next - e) <= kRelativeTolerance * next;
    e = next;
    if (settled) {
      out.converged = true;
      break;
    }
  }
  if (!out.converged) return out;
  out.e_bar = e;
  out.delta = DeltaAt(j, j.d_bar + e);
  out.qdot_bound = QdotErrorBound(out.delta, j.beta, j.gamma, j.eta3);
  out.q_bound = QErrorBound(out.delta, j.beta, j.eta3);
  return out;
}

Vec FeedforwardRate(const Manipulator& nominal, const Reference& reference, double horizon) {
  const auto data = nominal.CreateData();
  auto feedforward = [&](double t) {
    const ReferenceSample r = reference.Evaluate(t);
    return Vec(nominal.InverseDynamics(r.q, r.qdot, r.qddot, *data));
  };
  Vec worst = Vec::Zero(nominal.dof());
  const int n = static_cast<int>(std::ceil(horizon / kRateGrid));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(horizon, k * kRateGrid);
    const Vec rate = (feedforward(t + kRateStep) - feedforward(std::max(0.0, t - kRateStep))) /
                     (t + kRateStep - std::max(0.0, t - kRateStep));
    const ReferenceSample r = reference.Evaluate(t);
    const Vec accel = nominal.M(r.q, *data).ldlt().solve(rate);
    worst = worst.cwiseMax(accel.cwiseAbs());
  }
  return worst;
}

}  // namespace tsm
