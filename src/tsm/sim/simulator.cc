#include "tsm/sim/simulator.h"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "tsm/common/error.h"
#include "tsm/common/random.h"

namespace tsm {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;  // [q; q̇]

Vec Head(const State& x, int n) { return Eigen::Map<const Eigen::VectorXd>(x.data(), n); }
Vec Tail(const State& x, int n) { return Eigen::Map<const Eigen::VectorXd>(x.data() + n, n); }

// One run: owns the scratch state; the loop and options are read-only.
class Run {
 public:
  Run(const ClosedLoop& loop, const SimulationOptions& options,
      const std::vector<Observer*>& observers)
      : loop_(loop),
        opt_(options),
        observers_(observers),
        n_(loop.dof()),
        rng_(options.noise_seed, /*stream=*/0x6d656173ULL) {}

  SimulationResult Execute() {
    State x(2 * n_);
    Eigen::Map<Eigen::VectorXd>(x.data(), n_) = loop_.q0;
    Eigen::Map<Eigen::VectorXd>(x.data() + n_, n_) = loop_.qdot0;
    if (opt_.implementation == Implementation::kSampled) {
      RunSampled(x);
    } else if (opt_.method == IntegratorMethod::kDopri5) {
      RunAdaptive(x);
    } else {
      RunFixed(x);
    }
    return result_;
  }

 private:
  // τ of the law at the true state (continuous implementation).
  Vec AppliedTorque(double t, const Vec& q, const Vec& qdot) const {
    return loop_.torque_limit.Apply(
        loop_.controller->Compute(q, qdot, loop_.reference->Evaluate(t)).tau);
  }

  // The plant right-hand side with τ either evaluated (continuous) or held.
  void Rhs(const State& x, State& dxdt, double t) const {
    const Vec q = Head(x, n_), qdot = Tail(x, n_);
    const Vec tau = held_ ? held_tau_ : AppliedTorque(t, q, qdot);
    const Vec qddot = loop_.PlantAcceleration(t, q, qdot, tau);
    for (int i = 0; i < n_; ++i) {
      dxdt[i] = qdot(i);
      dxdt[n_ + i] = qddot(i);
    }
  }

  auto System() {
    return [this](const State& x, State& dxdt, double t) { Rhs(x, dxdt, t); };
  }

  // Checks the state after a step; false (and a status) when the run must end.
  bool Healthy(const State& x, double t) {
    double largest = 0.0;
    for (double v : x) {
      if (!std::isfinite(v)) return Fail(SimulationStatus::kNonFinite, t, "non-finite state");
      largest = std::max(largest, std::fabs(v));
    }
    if (largest > opt_.divergence_limit) {
      return Fail(SimulationStatus::kDiverged, t,
                  "|state| = " + FormatValue(largest) + " exceeds divergence_limit " +
                      FormatValue(opt_.divergence_limit));
    }
    if (++result_.steps > opt_.max_steps) {
      return Fail(SimulationStatus::kStepLimit, t, "more than max_steps integration steps");
    }
    return true;
  }

  bool Fail(SimulationStatus status, double t, const std::string& what) {
    result_.status = status;
    result_.message = what + " at t = " + FormatValue(t) + " s";
    return false;
  }

  // Emits one observation; tau_cmd is the commanded torque in force at t.
  bool Observe(double t, const State& x, const Vec& tau_cmd) {
    StepRecord r;
    r.t = t;
    r.q = Head(x, n_);
    r.qdot = Tail(x, n_);
    r.ref = loop_.reference->Evaluate(t);
    r.e = r.q - r.ref.q;
    r.edot = r.qdot - r.ref.qdot;
    r.s = loop_.controller->surface().s(r.e, r.edot);
    r.tau_cmd = tau_cmd;
    r.tau = loop_.torque_limit.Apply(tau_cmd);
    r.disturbance = loop_.disturbance.Evaluate(t, n_);
    if (!r.tau_cmd.allFinite()) return Fail(SimulationStatus::kNonFinite, t, "non-finite torque");
    for (Observer* o : observers_) o->Observe(r);
    result_.t_end = t;
    return true;
  }

  Vec CommandAt(double t, const State& x) const {
    return loop_.controller->Compute(Head(x, n_), Tail(x, n_), loop_.reference->Evaluate(t)).tau;
  }

  void RunFixed(State& x) {
    const std::int64_t steps = std::max<std::int64_t>(1, std::ceil(opt_.horizon / opt_.dt - 1e-9));
    const double h = opt_.horizon / steps;
    odeint::runge_kutta4<State> stepper;
    if (!Observe(0.0, x, CommandAt(0.0, x))) return;
    for (std::int64_t k = 0; k < steps; ++k) {
      stepper.do_step(System(), x, k * h, h);
      const double t = (k + 1) * h;
      if (!Healthy(x, t) || !Observe(t, x, CommandAt(t, x))) return;
    }
  }

  void RunAdaptive(State& x) {
    auto controlled =
        odeint::make_controlled(opt_.abs_tol, opt_.rel_tol, odeint::runge_kutta_dopri5<State>());
    odeint::runge_kutta4<State> floor_stepper;
    double t = 0.0, h = std::min(opt_.dt, 1e-4);
    if (!Observe(0.0, x, CommandAt(0.0, x))) return;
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
      if (!Healthy(x, t) || !Observe(t, x, CommandAt(t, x))) return;
    }
  }

  // Measured state: true state plus seeded white noise.
  void Measure(const State& x, Vec& q, Vec& qdot) {
    q = Head(x, n_);
    qdot = Tail(x, n_);
    for (int i = 0; i < opt_.noise_sigma_q.size(); ++i)
      q(i) += opt_.noise_sigma_q(i) * rng_.Normal();
    for (int i = 0; i < opt_.noise_sigma_qdot.size(); ++i) {
      qdot(i) += opt_.noise_sigma_qdot(i) * rng_.Normal();
    }
  }

  void RunSampled(State& x) {
    const double period = 1.0 / opt_.sample_rate_hz;
    const std::int64_t samples =
        std::max<std::int64_t>(1, std::ceil(opt_.horizon * opt_.sample_rate_hz - 1e-9));
    const int substeps = std::max(1, static_cast<int>(std::ceil(period / opt_.dt - 1e-9)));
    odeint::runge_kutta4<State> stepper;
    held_ = true;
    Vec qm, qdotm;
    for (std::int64_t k = 0; k < samples; ++k) {
      const double t0 = k * period;
      const double t1 = std::min(opt_.horizon, (k + 1) * period);
      Measure(x, qm, qdotm);
      const Vec tau_cmd = loop_.controller->Compute(qm, qdotm, loop_.reference->Evaluate(t0)).tau;
      held_tau_ = loop_.torque_limit.Apply(tau_cmd);
      if (!Observe(t0, x, tau_cmd)) return;
      const double h = (t1 - t0) / substeps;
      for (int j = 0; j < substeps; ++j) {
        stepper.do_step(System(), x, t0 + j * h, h);
        const double t = j + 1 == substeps ? t1 : t0 + (j + 1) * h;
        if (!Healthy(x, t)) return;
        if (j + 1 < substeps && !Observe(t, x, tau_cmd)) return;
      }
    }
    Measure(x, qm, qdotm);
    Observe(opt_.horizon, x,
            loop_.controller->Compute(qm, qdotm, loop_.reference->Evaluate(opt_.horizon)).tau);
  }

  const ClosedLoop& loop_;
  const SimulationOptions& opt_;
  const std::vector<Observer*>& observers_;
  const int n_;
  Rng rng_;
  bool held_ = false;
  Vec held_tau_;
  SimulationResult result_;
};

}  // namespace

std::string ToString(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::kOk:
      return "ok";
    case SimulationStatus::kDiverged:
      return "diverged";
    case SimulationStatus::kNonFinite:
      return "non_finite";
    case SimulationStatus::kStepLimit:
      return "step_limit";
  }
  return "unknown";
}

SimulationResult Simulate(const ClosedLoop& loop, const SimulationOptions& options,
                          const std::vector<Observer*>& observers) {
  loop.Validate();
  options.Validate();
  return Run(loop, options, observers).Execute();
}

}  // namespace tsm
