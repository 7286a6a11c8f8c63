#include "tsm/design/sampled_error_map.h"

#include <algorithm>
#include <string>

#include "tsm/common/error.h"

namespace tsm {

SampledErrorMap::SampledErrorMap(double period, double beta, double gamma,
                                 std::shared_ptr<const ReachingLaw> law, int joint, double w_bar)
    : period_(period),
      beta_(beta),
      gamma_(gamma),
      law_(std::move(law)),
      joint_(joint),
      w_bar_(w_bar) {
  RequireGreater("sample period", period, 0.0);
  RequireGreater("beta", beta, 0.0);
  RequireOpenInterval("gamma", gamma, 1.0, 2.0);
  RequireAtLeast("w_bar", w_bar, 0.0);
  if (!law_ || joint < 0 || joint >= law_->dof())
    throw InvalidArgument("joint", std::to_string(joint + 1) + " is not a joint of the law");
}

Enclosure SlidingVariable(const Box2& x, double beta, double gamma) {
  const Enclosure power = beta * SigPow(x.edot, gamma);
  return Rounded(x.e + power, std::max(norm(x.e), norm(power)));  // eq. (13)
}

Box2 SampledErrorMap::Measured(const Box2& x, const MeasurementError& m) {
  return {Rounded(x.e + Symmetric(m.e), std::max(norm(x.e), m.e)),
          Rounded(x.edot + Symmetric(m.edot), std::max(norm(x.edot), m.edot))};
}

Enclosure SampledErrorMap::Command(const Box2& measured) const {
  const Enclosure s = SlidingVariable(measured, beta_, gamma_);
  const Enclosure r = MonotoneImage(
      s, [this](double v) { return law_->r(joint_, v); }, 8);
  // eq. (24) with the signed power of docs/paper.md misprint 1
  const Enclosure phi = SigPow(measured.edot, 2.0 - gamma_) / (beta_ * gamma_);
  return Rounded(-r - phi, std::max(norm(r), norm(phi)));
}

Box2 SampledErrorMap::Image(const Box2& x, const MeasurementError& m) const {
  return Advance(x, Command(Measured(x, m)));
}

Box2 SampledErrorMap::Advance(const Box2& x, const Enclosure& command) const {
  const double t = period_;
  const Enclosure accel = command + Symmetric(w_bar_);
  return {Rounded(x.e + t * x.edot + (0.5 * t * t) * accel,
                  std::max({norm(x.e), t * norm(x.edot), t * t * norm(accel)})),
          Rounded(x.edot + t * accel, std::max(norm(x.edot), t * norm(accel)))};
}

Box2 SampledErrorMap::Between(const Box2& x, const MeasurementError& m) const {
  const Enclosure tau(0.0, period_);
  const Enclosure accel = Command(Measured(x, m)) + Symmetric(w_bar_);
  return {Rounded(x.e + tau * x.edot + (0.5 * square(tau)) * accel,
                  std::max({norm(x.e), period_ * norm(x.edot), period_ * period_ * norm(accel)})),
          Rounded(x.edot + tau * accel, std::max(norm(x.edot), period_ * norm(accel)))};
}

}  // namespace tsm
