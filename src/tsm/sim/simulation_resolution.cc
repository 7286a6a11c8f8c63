#include "tsm/sim/simulation_resolution.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tsm/common/format.h"

namespace tsm {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr int kScalePoints = 2000;  ///< samples of q_d over the horizon for its largest |q_d|

SignalResolution Resolution(const Vec& scale, double steps, const SimulationOptions& o) {
  const bool adaptive =
      o.implementation == Implementation::kContinuous && o.method == IntegratorMethod::kDopri5;
  SignalResolution r{scale, scale * (kEpsilon * std::sqrt(steps)), Vec::Zero(scale.size()), steps};
  if (adaptive) r.integrator = (o.abs_tol + o.rel_tol * scale.array()).matrix();
  return r;
}

Vec Max(const Vec& a, const Vec& b) { return a.cwiseMax(b); }

}  // namespace

double SignalResolution::At(int j) const { return std::max(floating_point(j), integrator(j)); }

Vec SignalResolution::Values() const { return floating_point.cwiseMax(integrator); }

std::string SignalResolution::Explain(int j, const std::string& unit) const {
  if (integrator(j) >= floating_point(j)) {
    return FormatShort(integrator(j)) + " " + unit + " (dopri5's abs_tol + rel_tol x " +
           FormatShort(scale(j)) + " " + unit + ", the trajectory's scale)";
  }
  return FormatShort(floating_point(j)) + " " + unit +
         " (machine epsilon x the trajectory's scale " + FormatShort(scale(j)) + " " + unit +
         " x sqrt(" + FormatShort(steps) + " steps))";
}

SimulationResolution ResolutionOf(const Reference& reference, const Vec& q0, const Vec& qdot0,
                                  const SimulationOptions& options) {
  const ReferenceSample start = reference.Evaluate(0.0);
  Vec q_scale = q0.cwiseAbs().cwiseMax((q0 - start.q).cwiseAbs());
  Vec qdot_scale = qdot0.cwiseAbs().cwiseMax((qdot0 - start.qdot).cwiseAbs());
  for (int k = 0; k <= kScalePoints; ++k) {
    const ReferenceSample x = reference.Evaluate(options.horizon * k / kScalePoints);
    q_scale = q_scale.cwiseMax(x.q.cwiseAbs());
    qdot_scale = qdot_scale.cwiseMax(x.qdot.cwiseAbs());
  }
  const double steps = std::max(1.0, std::ceil(options.horizon / options.dt));
  return {Resolution(q_scale, steps, options), Resolution(qdot_scale, steps, options)};
}

SimulationResolution Coarser(const SimulationResolution& a, const SimulationResolution& b) {
  auto max = [](const SignalResolution& x, const SignalResolution& y) {
    return SignalResolution{Max(x.scale, y.scale), Max(x.floating_point, y.floating_point),
                            Max(x.integrator, y.integrator), std::max(x.steps, y.steps)};
  };
  return {max(a.q, b.q), max(a.qdot, b.qdot)};
}

}  // namespace tsm
