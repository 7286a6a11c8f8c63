// The continuous adaptive (dopri5) driver of a simulation run.
#include "tsm/sim/simulation_run.h"

namespace tsm::sim_internal {

// Observes the adaptive loop at an accepted point (t, x), where the law
// sees the true state, and leaves dx/dt there in `dxdt`.
bool Run::ObserveContinuous(double t, const State& x, State& dxdt) {
  const PointControl p = ControlAt(t, x, dxdt);
  return Observe(t, x, dxdt, p.u.tau, p.tau, &p.u.s);
}

void Run::RunAdaptive(State& x) {
  auto controlled =
      odeint::make_controlled(opt_.abs_tol, opt_.rel_tol, odeint::runge_kutta_dopri5<State>());
  odeint::runge_kutta4<State> floor_stepper;
  double t = 0.0, h = std::min(opt_.dt, 1e-4);
  State dxdt(n_);  // observed only: dopri5 keeps its own
  if (!ObserveContinuous(0.0, x, dxdt)) return;
  while (t < opt_.horizon) {
    h = std::min({h, opt_.dt, opt_.horizon - t});
    if (controlled.try_step(System(), x, t, h) == odeint::fail) {
      if (h >= opt_.min_step) continue;  // retry with the reduced step
      h = std::min(opt_.min_step, opt_.horizon - t);
      floor_stepper.do_step(System(), x, t, h);
      t += h;
      ++result_.forced_steps;
      // dopri5 is FSAL: it caches dx/dt at the last point it accepted. The
      // floor step moved the state, so that cache is stale; drop it.
      controlled.reset();
    }
    if (opt_.horizon - t < 1e-12) t = opt_.horizon;
    if (!Healthy(x, t) || !ObserveContinuous(t, x, dxdt)) return;
  }
}

}  // namespace tsm::sim_internal
