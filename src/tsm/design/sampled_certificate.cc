#include "tsm/design/sampled_certificate.h"

#include <algorithm>
#include <cmath>

#include "tsm/common/error.h"

namespace tsm {
namespace {

constexpr int kFixedPointIterations = 200;
constexpr double kFixedPointTolerance = 1e-9;
// The domain around a set found: its hull this much wider, plus two cells.
constexpr double kShrinkMargin = 1.25;
// The grid per axis: kCells at kCellsPeriod and above, finer as √ of a shorter period.
constexpr int kCells = 256, kMaxCells = 768;
constexpr double kCellsPeriod = 1e-3;

MeasurementError ErrorAt(const SampledMeasurement& m, double period, double edot_half,
                         double accel) {
  // Between samples |q̃̇| <= edot_half + T·accel; an input `age` old differs
  // from the state by at most age times the rate of each coordinate.
  return {m.e_error + m.age * (edot_half + period * accel),
          m.edot_error + m.age * accel + m.velocity_lag * (accel + m.qddot_ref)};
}

int CellsFor(double period) {
  return std::clamp(static_cast<int>(std::lround(kCells * std::sqrt(kCellsPeriod / period))),
                    kCells, kMaxCells);
}

// F^steps(x), and in `reach` the hull of every state on the way (between
// samples too), in `command_step` the most the law's output moves from one
// of those samples to the next.
Box2 Steps(const SampledErrorMap& map, const Box2& x, const MeasurementError& m, int steps,
           Box2* reach, double* command_step = nullptr) {
  Box2 b = x;
  for (int k = 0; k < steps; ++k) {
    if (reach) {
      const Box2 between = map.Between(b, m);
      *reach = k == 0 ? between : Box2{hull(reach->e, between.e), hull(reach->edot, between.edot)};
    }
    const Box2 next = map.Image(b, m);
    if (command_step) {
      const Box2 both{hull(b.e, next.e), hull(b.edot, next.edot)};
      *command_step =
          std::max(*command_step, width(map.Command(SampledErrorMap::Measured(both, m))));
    }
    b = next;
  }
  return b;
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

namespace {

// The certificate with closure steps of `steps` samples.
JointCertificate CertifyWithSteps(const SampledErrorMap& map, const SampledMeasurement& meas,
                                  double e_half, double edot_half, int steps,
                                  const CertificateOptions& options) {
  const int cells = options.cells > 0 ? options.cells : CellsFor(map.period());
  JointCertificate best;
  best.steps = steps;
  best.reason = "no invariant set within |q~| <= " + FormatValue(options.max_half_width_e) +
                " rad, |q~dot| <= " + FormatValue(options.max_half_width_edot) + " rad/s";
  for (int round = 0; round < options.max_rounds; ++round) {
    if (!(e_half <= options.max_half_width_e && edot_half <= options.max_half_width_edot)) break;
    JointCertificate c;
    c.steps = steps;
    c.rounds = best.rounds + 1;
    best.rounds = c.rounds;
    if (!DomainBounds(map, meas, e_half, edot_half, c.measurement, c.command)) {
      if (!best.certified)
        best.reason = "the law's input errors grow with its command without bound";
      break;
    }
    c.accel = c.command + map.w_bar();
    c.domain = {Symmetric(e_half), Symmetric(edot_half)};
    auto set = std::make_shared<Paving>(c.domain, cells, cells);
    set->Close(0.0, 0.0,
               [&](const Box2& x) { return Steps(map, x, c.measurement, steps, nullptr); });
    if (set->escaped()) {
      if (best.certified) break;  // shrunk too far: keep the last set that held
      e_half *= 2.0;
      edot_half *= 2.0;
      continue;
    }
    c.certified = true;
    c.cells = set->count();
    set->ForEachMarked([&](const Box2& cell) {
      Box2 reach = cell;
      Steps(map, cell, c.measurement, steps, &reach);
      c.q_error = std::max(c.q_error, norm(reach.e));
      c.qdot_error = std::max(c.qdot_error, norm(reach.edot));
      c.s = std::max(c.s, norm(SlidingVariable(reach, map.beta(), map.gamma())));
      c.command_on_set = std::max(
          c.command_on_set, norm(map.Command(SampledErrorMap::Measured(reach, c.measurement))));
    });
    c.set = set;
    const bool improved = !best.certified ||
                          c.q_error < (1.0 - options.improvement) * best.q_error ||
                          c.qdot_error < (1.0 - options.improvement) * best.qdot_error;
    if (!best.certified || c.q_error <= best.q_error) best = c;
    if (!improved) break;
    const Box2 h = set->Hull();
    e_half = kShrinkMargin * norm(h.e) + 2.0 * width(c.domain.e) / cells;
    edot_half = kShrinkMargin * norm(h.edot) + 2.0 * width(c.domain.edot) / cells;
  }
  return best;
}

}  // namespace

double CommandStepOnSet(const SampledErrorMap& map, const JointCertificate& c) {
  double out = 0.0;
  if (c.set)
    c.set->ForEachMarked(
        [&](const Box2& cell) { Steps(map, cell, c.measurement, c.steps, nullptr, &out); });
  return out;
}

JointCertificate CertifyJoint(const SampledErrorMap& map, const SampledMeasurement& meas,
                              double e_half, double edot_half, const CertificateOptions& options) {
  JointCertificate out;
  for (int k = 0, steps = options.steps; k < 3; ++k, steps *= 4) {
    out = CertifyWithSteps(map, meas, e_half, edot_half, steps, options);
    if (out.certified) break;
  }
  return out;
}

}  // namespace tsm
