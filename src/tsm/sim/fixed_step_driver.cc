// The continuous fixed-step RK4 driver of a simulation run.
#include "tsm/sim/sample_schedule.h"
#include "tsm/sim/simulation_run.h"

namespace tsm::sim_internal {

// Advances x over [t, t + h] from the law `p` and dx/dt `dxdt` at (t, x),
// pooling the torques of the pieces it keeps; a piece whose stages do not
// resolve the law is taken again as two halves while `halvings` is below
// kMaxHalvings and the run's halving work lasts.
void Run::AdvanceResolved(odeint::runge_kutta4<State>& stepper, State& x, double t, double h,
                          const PointControl& p, const State& dxdt, int halvings) {
  const State x0 = x;
  step_mean_.StartPiece(p.u.tau, p.tau);
  torque_scale_ = std::max(torque_scale_, p.tau.cwiseAbs().maxCoeff());
  Advance(stepper, x, dxdt, t, h);
  if (halvings >= kMaxHalvings || halving_work_left_ < 2 ||
      step_mean_.PieceResolved(torque_scale_)) {
    step_mean_.KeepPiece(h);
    return;
  }
  x = x0;
  halving_work_left_ -= 2;  // the piece just taken, and one more
  const double half = h / 2.0;
  AdvanceResolved(stepper, x, t, half, p, dxdt, halvings + 1);
  State dxdt_mid(n_);
  const PointControl mid = ControlAt(t + half, x, dxdt_mid);
  AdvanceResolved(stepper, x, t + half, half, mid, dxdt_mid, halvings + 1);
}

// Under a law continuous in s, each observation of the own plant carries
// the torques of the step that follows it averaged with RK4's weights (and
// over its pieces by duration), and q̈ = Δq̇/h: where the law is too stiff
// for the step (sig(s)^ρ near s = 0), the stages straddle the surface and
// the torque at the step's start alone is far from the one that moved the
// state; such a step is taken again in halves (AdvanceResolved). A switching
// law's records keep the torque at the step's start (its switching is what
// an actuator would see); an engine holds that torque over its step.
void Run::RunFixed(State& x) {
  const auto [steps, h] = FixedStepOf(opt_);
  odeint::runge_kutta4<State> stepper;
  const bool averaged = !engine_ && loop_.controller->law().continuous();
  step_mean_.stages = averaged ? 4 : 1;
  halving_work_left_ = averaged ? kHalvingWorkPerStep * steps : 0;
  State dxdt(n_), x0(n_), dxdt0(n_);
  PointControl p = ControlAt(0.0, x, dxdt), next;
  for (std::int64_t k = 0; k < steps; ++k) {
    x0 = x;
    dxdt0 = dxdt;
    step_mean_.Start(n_);
    AdvanceResolved(stepper, x, k * h, h, p, dxdt0, 0);
    const double t = (k + 1) * h;
    const bool healthy = Healthy(x, t);
    if (healthy) next = ControlAt(t, x, dxdt);
    if (step_mean_.step_pieces() > 1) ++result_.halved_steps;
    if (averaged) {  // dxdt0 becomes the step's mean: q̈ = Δq̇/h
      for (int i = 0; i < n_; ++i) dxdt0[n_ + i] = (x[n_ + i] - x0[n_ + i]) / h;
    }
    step_mean_.Finish();
    // A mean of saturated pieces may round past the limit by an ulp.
    Assign(step_mean_.tau, loop_.torque_limit.Apply(step_mean_.tau));
    // A failed step still shows the instant it started from.
    if (!Observe(k * h, x0, dxdt0, step_mean_.cmd, step_mean_.tau, &p.u.s) || !healthy) {
      return;
    }
    std::swap(p, next);
  }
  Observe(steps * h, x, dxdt, p.u.tau, p.tau, &p.u.s);
}

}  // namespace tsm::sim_internal
