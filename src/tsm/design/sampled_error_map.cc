#include "tsm/design/sampled_error_map.h"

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
  return x.e + beta * SigPow(x.edot, gamma);  // eq. (13)
}

Box2 SampledErrorMap::Measured(const Box2& x, const MeasurementError& m) {
  return {x.e + Symmetric(m.e), x.edot + Symmetric(m.edot)};
}

Enclosure SampledErrorMap::Command(const Box2& measured) const {
  const Enclosure s = SlidingVariable(measured, beta_, gamma_);
  const Enclosure r = MonotoneImage(s, [this](double v) { return law_->r(joint_, v); }, 8);
  // eq. (24) with the signed power of docs/paper.md misprint 1
  return -r - SigPow(measured.edot, 2.0 - gamma_) / (beta_ * gamma_);
}

Box2 SampledErrorMap::Image(const Box2& x, const MeasurementError& m) const {
  const double t = period_;
  const Enclosure accel = Command(Measured(x, m)) + Symmetric(w_bar_);
  return {x.e + t * x.edot + (0.5 * t * t) * accel, x.edot + t * accel};
}

}  // namespace tsm
