// The sampled driver of a simulation run: the law at the sample instants on
// the measurement, its torque held (and switched after the hardware's delay)
// over each sample interval.
#include "tsm/sim/sample_schedule.h"
#include "tsm/sim/simulation_run.h"

namespace tsm::sim_internal {
namespace {

// A delayed torque switch within this fraction of a substep of the substep's
// end happens at the end (t_k + f T and t_k + j T/substeps round apart).
constexpr double kSwitchTolerance = 1e-9;

}  // namespace

// dx/dt at (t, x) under the held torque (and, with an engine, its load).
void Run::HeldDerivative(double t, const State& x, State& dxdt) {
  if (engine_) {
    LoadEngine(t, x, held_tau_, dxdt);
  } else {
    Derivative(t, x, held_tau_, dxdt);
  }
}

// Measurement (q, q̇) = true state plus seeded white noise.
void Run::AddNoise(Vec& q, Vec& qdot) {
  for (int i = 0; i < opt_.noise_sigma_q.size(); ++i) q(i) += opt_.noise_sigma_q(i) * rng_.Normal();
  for (int i = 0; i < opt_.noise_sigma_qdot.size(); ++i) {
    qdot(i) += opt_.noise_sigma_qdot(i) * rng_.Normal();
  }
}

// The law on the measurement at sample instant t; without noise its s is
// the observed one. The torque it gives is applied SwitchOffset() later
// (now, unless the delay has a fractional part). Leaves dx/dt at (t, x)
// under the torque applied now in `dxdt`.
bool Run::SampleAndObserve(double t, const State& x, State& dxdt) {
  if (switch_pending_) Switch();  // the last interval ended before its switch
  Vec qm = Joints(x, 0, n_), qdotm = Joints(x, n_, n_);
  if (!exact_) {  // else both pass the measurement unchanged
    AddNoise(qm, qdotm);
    hardware_->Measure(qm, qdotm);
  }
  const ControlOutput u = Control(t, qm, qdotm);
  Assign(held_cmd_, u.tau);
  Assign(next_tau_, hardware_->Actuate(u.tau, loop_.torque_limit));
  switch_pending_ = true;
  if (hardware_->SwitchOffset() == 0.0) Switch();
  HeldDerivative(t, x, dxdt);
  return Observe(t, x, dxdt, held_cmd_, held_tau_, exact_ ? &u.s : nullptr);
}

void Run::Switch() {
  Assign(held_tau_, next_tau_);
  switch_pending_ = false;
}

// Observes between sample instants under the held torque; leaves dx/dt.
bool Run::ObserveHeld(double t, const State& x, State& dxdt) {
  HeldDerivative(t, x, dxdt);
  return Observe(t, x, dxdt, held_cmd_, held_tau_);
}

// One substep [a, a + h] under the held torque. A pending switch inside it
// splits it there; one at its end (to rounding) happens before the end is
// observed, so that an observation shows the torque applied from then on.
// The observation grid stays the same.
void Run::AdvanceHeld(odeint::runge_kutta4<State>& stepper, State& x, State& dxdt, double a,
                      double h, double t_switch) {
  const double b = a + h, tolerance = kSwitchTolerance * h;
  if (switch_pending_ && t_switch < b - tolerance) {
    Advance(stepper, x, dxdt, a, t_switch - a);
    Switch();
    HeldDerivative(t_switch, x, dxdt);
    Advance(stepper, x, dxdt, t_switch, b - t_switch);
  } else {
    Advance(stepper, x, dxdt, a, h);
  }
  if (switch_pending_ && t_switch <= b + tolerance) Switch();
}

void Run::RunSampled(State& x) {
  const SampledSchedule schedule = SampledScheduleOf(opt_);
  opt_.hardware.Validate(n_);
  hardware_.emplace(opt_.hardware, schedule.period, n_);
  odeint::runge_kutta4<State> stepper;
  State dxdt(n_);
  held_ = true;
  held_tau_.setZero(n_);  // what the actuator applies before the first command arrives
  for (std::int64_t k = 0; k < schedule.samples; ++k) {
    const SampledSchedule::Interval interval = schedule.Sample(k);
    if (!SampleAndObserve(interval.t0, x, dxdt)) return;
    const double t_switch = interval.t0 + hardware_->SwitchOffset();
    for (int j = 0; j < schedule.substeps; ++j) {
      AdvanceHeld(stepper, x, dxdt, interval.t0 + j * interval.h, interval.h, t_switch);
      const double t = schedule.SubstepEnd(interval, j);
      if (!Healthy(x, t)) return;
      if (j + 1 < schedule.substeps && !ObserveHeld(t, x, dxdt)) return;
    }
  }
  SampleAndObserve(opt_.horizon, x, dxdt);
}

}  // namespace tsm::sim_internal
