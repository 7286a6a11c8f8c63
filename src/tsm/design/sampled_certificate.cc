#include "tsm/design/sampled_certificate.h"

#include <algorithm>
#include <cmath>

namespace tsm {
namespace {

constexpr int kFixedPointIterations = 200;
constexpr double kFixedPointTolerance = 1e-9;
// The domain around a set found: its hull this much wider, plus two cells.
constexpr double kShrinkMargin = 1.25;

MeasurementError ErrorAt(const SampledMeasurement& m, double period, double edot_half,
                         double accel) {
  // Between samples |q̃̇| <= edot_half + T·accel; an input `age` old differs
  // from the state by at most age times the rate of each coordinate.
  return {m.e_error + m.age * (edot_half + period * accel),
          m.edot_error + m.age * accel + m.velocity_lag * (accel + m.qddot_ref)};
}

double CommandBound(const SampledErrorMap& map, const Box2& domain, const MeasurementError& e) {
  return norm(map.Command(SampledErrorMap::Measured(domain, e)));
}

}  // namespace

bool DomainBounds(const SampledErrorMap& map, const SampledMeasurement& meas, double e_half,
                  double edot_half, MeasurementError& error, double& command) {
  const Box2 domain{Symmetric(e_half), Symmetric(edot_half)};
  command = CommandBound(map, domain, ErrorAt(meas, map.period(), edot_half, map.w_bar()));
  for (int it = 0; it < kFixedPointIterations; ++it) {
    // A slightly larger trial value that reproduces itself is an upper bound.
    const double trial = command * (1.0 + kFixedPointTolerance) + 1e-300;
    error = ErrorAt(meas, map.period(), edot_half, trial + map.w_bar());
    const double next = CommandBound(map, domain, error);
    if (!std::isfinite(next)) return false;
    if (next <= trial) {
      command = trial;
      return true;
    }
    command = next;
  }
  return false;
}

JointCertificate CertifyJoint(const SampledErrorMap& map, const SampledMeasurement& meas,
                              double e_half, double edot_half, const CertificateOptions& options) {
  JointCertificate best;
  best.reason = "no invariant set within |q~| <= " + std::to_string(options.max_half_width_e) +
                " rad, |q~dot| <= " + std::to_string(options.max_half_width_edot) + " rad/s";
  for (int round = 0; round < options.max_rounds; ++round) {
    if (!(e_half <= options.max_half_width_e && edot_half <= options.max_half_width_edot)) break;
    JointCertificate c;
    c.rounds = best.rounds + 1;
    best.rounds = c.rounds;
    if (!DomainBounds(map, meas, e_half, edot_half, c.measurement, c.command)) {
      if (best.certified) break;
      e_half *= 2.0;  // a larger domain cannot help; report why
      best.reason = "the law's input errors grow with its command without bound";
      break;
    }
    c.accel = c.command + map.w_bar();
    c.domain = {Symmetric(e_half), Symmetric(edot_half)};
    auto set = std::make_shared<Paving>(c.domain, options.cells_e, options.cells_edot, 0.0,
                                        options.grading_edot);
    set->Close(0.0, 0.0, [&](const Box2& x) { return map.Image(x, c.measurement); });
    if (set->escaped()) {
      if (best.certified) break;  // shrunk too far: keep the last set that held
      e_half *= 2.0;
      edot_half *= 2.0;
      continue;
    }
    c.certified = true;
    c.cells = set->count();
    auto between = [&](const Box2& b) { return map.Between(b, c.measurement); };
    c.q_error = set->MaxAbs([&](const Box2& b) { return between(b).e; });
    c.qdot_error = set->MaxAbs([&](const Box2& b) { return between(b).edot; });
    c.s = set->MaxAbs(
        [&](const Box2& b) { return SlidingVariable(between(b), map.beta(), map.gamma()); });
    c.command_on_set = set->MaxAbs([&](const Box2& b) {
      return map.Command(SampledErrorMap::Measured(b, c.measurement));
    });
    c.set = set;
    const bool improved =
        !best.certified || c.q_error < (1.0 - options.improvement) * best.q_error ||
        c.qdot_error < (1.0 - options.improvement) * best.qdot_error;
    if (!best.certified || c.q_error <= best.q_error) best = c;
    if (!improved) break;
    const Box2 h = set->Hull();
    e_half = kShrinkMargin * norm(h.e) + 2.0 * width(c.domain.e) / options.cells_e;
    edot_half = kShrinkMargin * norm(h.edot) + 2.0 * width(c.domain.edot) / options.cells_edot;
  }
  return best;
}

}  // namespace tsm
