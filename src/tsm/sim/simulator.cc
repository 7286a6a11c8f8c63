#include "tsm/sim/simulator.h"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/sim/stage_resolution.h"

namespace tsm {
namespace {

namespace odeint = boost::numeric::odeint;

// The fixed RK4 step: `steps` steps of h that end exactly at the horizon.
struct FixedStep {
  std::int64_t steps;
  double h;
};
FixedStep FixedStepOf(const SimulationOptions& o) {
  const std::int64_t steps = std::max<std::int64_t>(1, std::ceil(o.horizon / o.dt - 1e-9));
  return {steps, o.horizon / steps};
}

// The time grid of a sampled run: sample k holds its torque over
// [t0, t1] = [k T, min(horizon, (k + 1) T)], integrated in `substeps` RK4
// steps of h; the run observes at each sample instant, after each substep
// but the last, and at the horizon.
struct SampledSchedule {
  double period;
  std::int64_t samples;
  int substeps;
  double horizon;

  struct Interval {
    double t0, t1, h;
  };
  Interval Sample(std::int64_t k) const {
    const double t0 = k * period;
    const double t1 = std::min(horizon, (k + 1) * period);
    return {t0, t1, (t1 - t0) / substeps};
  }
  // The end of substep j of interval i.
  double SubstepEnd(const Interval& i, int j) const {
    return j + 1 == substeps ? i.t1 : i.t0 + (j + 1) * i.h;
  }
};
SampledSchedule SampledScheduleOf(const SimulationOptions& o) {
  const double period = 1.0 / o.sample_rate_hz;
  return {period, std::max<std::int64_t>(1, std::ceil(o.horizon * o.sample_rate_hz - 1e-9)),
          std::max(1, static_cast<int>(std::ceil(period / o.dt - 1e-9))), o.horizon};
}

// The usual step of a fixed-step run (a plant engine is prepared for it).
double UsualStep(const SimulationOptions& o) {
  if (o.implementation == Implementation::kSampled) return SampledScheduleOf(o).Sample(0).h;
  return FixedStepOf(o).h;
}

// A delayed torque switch within this fraction of a substep of the substep's
// end happens at the end (t_k + f T and t_k + j T/substeps round apart).
constexpr double kSwitchTolerance = 1e-9;

// RK4 evaluates the right-hand side at t + c h, c = 0, 1/2, 1/2, 1 (odeint's
// generic_rk_algorithm: t + stage.c * dt).
constexpr double kMidStage = 0.5, kEndStage = 1.0;

// A continuous step whose stages do not resolve the law
// (tsm/sim/stage_resolution.h) is taken again as two halves, recursively,
// down to h / 2^kMaxHalvings.
constexpr int kMaxHalvings = 5;
// Halving may spend at most this many extra RK4 steps per step of the run,
// in all: enough to resolve reaching instants and a stiff sliding phase,
// while a regime that even the finest pieces do not resolve (chattering,
// which halving does not cure) runs whole steps once it is spent.
constexpr std::int64_t kHalvingWorkPerStep = 2;
// The torque scale of that resolution (the largest |τ| so far) is at least
// this [N·m], so that a loop at rest does not ask for an exact torque.
constexpr double kTorqueScaleFloor = 1e-3;

// The integrator state [q; q̇] of an n-joint loop: 2n doubles in a buffer
// of fixed capacity, so a step allocates nothing. odeint sees a resizable
// range (range_algebra over the 2n entries; see the traits below), so one
// instantiation serves every joint count.
class State {
 public:
  using value_type = double;
  using iterator = double*;
  using const_iterator = const double*;

  State() { v_.fill(0.0); }
  explicit State(int n) : size_(2 * n) { v_.fill(0.0); }
  double& operator[](int i) { return v_[i]; }
  double operator[](int i) const { return v_[i]; }
  const double* data() const { return v_.data(); }
  iterator begin() { return v_.data(); }
  iterator end() { return v_.data() + size_; }
  const_iterator begin() const { return v_.data(); }
  const_iterator end() const { return v_.data() + size_; }
  int size() const { return size_; }
  void resize(int size) { size_ = size; }

 private:
  std::array<double, 2 * kMaxDof + kMaxDof> v_;  ///< + kMaxDof: Joints() reads a whole capacity
  int size_ = 0;
};

}  // namespace
}  // namespace tsm

// odeint's resizing of State: its temporaries take the size of the state.
namespace boost::numeric::odeint {
template <>
struct is_resizeable<tsm::State> : boost::true_type {};
template <>
struct same_size_impl<tsm::State, tsm::State> {
  static bool same_size(const tsm::State& a, const tsm::State& b) { return a.size() == b.size(); }
};
template <>
struct resize_impl<tsm::State, tsm::State> {
  static void resize(tsm::State& a, const tsm::State& b) { a.resize(b.size()); }
};
}  // namespace boost::numeric::odeint

namespace tsm {
namespace {

// The n entries of a state from `offset`: q (offset 0) or q̇ (offset n).
// Copies the whole capacity (kMaxDof entries, all initialised): a copy of
// fixed length is a few vector moves, where one of runtime length becomes a
// call to memcpy that costs more than copying a few joints.
Vec Joints(const State& x, int offset, int n) {
  Vec v(n);
  std::copy_n(x.data() + offset, kMaxDof, v.data());
  return v;
}

// to = from for n-joint vectors, entry by entry, for the same reason (the
// bound is fixed; entries past n are skipped, not read).
void Assign(Vec& to, const Vec& from) {
  const int n = static_cast<int>(from.size());
  to.resize(n);
  for (int i = 0; i < kMaxDof; ++i) {
    if (i < n) to(i) = from(i);
  }
}
void Assign(ReferenceSample& to, const ReferenceSample& from) {
  Assign(to.q, from.q);
  Assign(to.qdot, from.qdot);
  Assign(to.qddot, from.qddot);
}

// The values of a pure function of time at the last three distinct instants
// asked for. One RK4 step evaluates the right-hand side at t, twice at
// t + h/2 and at t + h, which is usually the next step's t; the continuous
// path observes t after the step, a sampled run at the sample instants. Per
// run, so never shared.
template <typename T>
class InstantCache {
 public:
  template <typename Evaluate>
  const T& At(double t, Evaluate&& evaluate) {
    for (const Entry& e : entries_) {
      if (e.t == t) return e.value;
    }
    Entry& e = entries_[next_];
    next_ = (next_ + 1) % kEntries;
    e.t = t;
    Assign(e.value, evaluate(t));
    return e.value;
  }

 private:
  struct Entry {
    double t = std::numeric_limits<double>::quiet_NaN();  // equal to no instant
    T value;
  };
  static constexpr int kEntries = 3;
  std::array<Entry, kEntries> entries_;
  int next_ = 0;
};

// One run of an n-joint loop: owns the scratch state (the plant's and the
// controller's workspaces among it); the loop and options are read-only.
class Run {
 public:
  Run(const ClosedLoop& loop, const SimulationOptions& options,
      const std::vector<Observer*>& observers)
      : loop_(loop),
        opt_(options),
        observers_(observers),
        n_(loop.dof()),
        noiseless_(options.noise_sigma_q.size() == 0 && options.noise_sigma_qdot.size() == 0),
        rng_(options.noise_seed, /*stream=*/0x6d656173ULL),
        plant_data_(loop.plant->CreateData()),
        controller_data_(loop.controller->CreateData()),
        engine_(loop.engine ? loop.engine->CreateStepper(UsualStep(options)) : nullptr) {
    for (Vec* v : {&record_.q, &record_.qdot, &record_.ref.q, &record_.ref.qdot, &record_.ref.qddot,
                   &record_.e, &record_.edot, &record_.s, &record_.tau_cmd, &record_.tau,
                   &record_.disturbance, &record_.qddot}) {
      v->resize(n_);
    }
  }

  SimulationResult Execute() {
    State x(n_);
    for (int i = 0; i < n_; ++i) {
      x[i] = loop_.q0(i);
      x[n_ + i] = loop_.qdot0(i);
    }
    if (engine_) {
      // The engine integrates the rigid plant: its friction is a stage force.
      const auto* friction = dynamic_cast<const FrictionalManipulator*>(loop_.plant.get());
      engine_->SetStageForce([this, friction](double t, const Vec&, const Vec& qdot, Vec& torque,
                                              Vec& acc) {
        (loop_.disturbance.level == DisturbanceLevel::kTorque ? torque : acc) += DisturbanceAt(t);
        if (friction) torque -= friction->friction().Torque(qdot);
      });
      engine_->SetState(loop_.q0, loop_.qdot0);
    }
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
  const ReferenceSample& ReferenceAt(double t) {
    return reference_.At(t, [this](double s) { return loop_.reference->Evaluate(s); });
  }

  const Vec& DisturbanceAt(double t) {
    return disturbance_.At(t, [this](double s) { return loop_.disturbance.Evaluate(s, n_); });
  }

  // The law at (t, q, q̇): the commanded τ and s of eq. (24), (13).
  ControlOutput Control(double t, const Vec& q, const Vec& qdot) {
    return loop_.controller->Compute(q, qdot, ReferenceAt(t), *controller_data_);
  }

  // dx/dt = [q̇; q̈] under the applied torque τ.
  void Derivative(double t, const Vec& q, const Vec& qdot, const Vec& tau, State& dxdt) {
    const Vec qddot = loop_.PlantAcceleration(q, qdot, tau, DisturbanceAt(t), *plant_data_);
    for (int i = 0; i < n_; ++i) {
      dxdt[i] = qdot(i);
      dxdt[n_ + i] = qddot(i);
    }
  }

  // The plant right-hand side with τ either evaluated (continuous) or held.
  void Rhs(const State& x, State& dxdt, double t) {
    const Vec q = Joints(x, 0, n_), qdot = Joints(x, n_, n_);
    if (held_) {
      Derivative(t, q, qdot, held_tau_, dxdt);
      return;
    }
    const ControlOutput u = Control(t, q, qdot);
    const Vec tau = loop_.torque_limit.Apply(u.tau);
    step_mean_.Add(u.tau, tau);
    Derivative(t, q, qdot, tau, dxdt);
  }

  auto System() {
    return [this](const State& x, State& dxdt, double t) { Rhs(x, dxdt, t); };
  }

  // Loads the plant engine, for its next step, with τ and the disturbance at
  // t, and leaves dx/dt at (t, x) in `dxdt`.
  void LoadEngine(double t, const State& x, const Vec& tau, State& dxdt) {
    const Vec& qddot = engine_->Load(t, tau);
    for (int i = 0; i < n_; ++i) {
      dxdt[i] = x[n_ + i];
      dxdt[n_ + i] = qddot(i);
    }
  }

  // dx/dt at (t, x) under the held torque (and, with an engine, its load).
  void HeldDerivative(double t, const State& x, State& dxdt) {
    if (engine_) {
      LoadEngine(t, x, held_tau_, dxdt);
    } else {
      Rhs(x, dxdt, t);
    }
  }

  // One step of h from t: the engine's under its load, or RK4 from dx/dt at t.
  void Advance(odeint::runge_kutta4<State>& rk4, State& x, const State& dxdt, double t, double h) {
    if (!engine_) {
      rk4.do_step(System(), x, dxdt, t, h);
      return;
    }
    engine_->Step(h);
    for (int i = 0; i < n_; ++i) {
      x[i] = engine_->q()(i);
      x[n_ + i] = engine_->qdot()(i);
    }
  }

  // Checks the state after a step, and counts the step; false (and a
  // status) when the run must end.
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

  // Emits one observation: tau_cmd is the commanded torque in force at t, tau
  // the applied one, dxdt the derivative at (t, x) under tau. `s`, when
  // given, is eq. (13) already evaluated on the true state at t (the law's
  // own s when it saw the true state).
  bool Observe(double t, const State& x, const State& dxdt, const Vec& tau_cmd, const Vec& tau,
               const Vec* s = nullptr) {
    for (int i = 0; i < n_; ++i) {
      if (!std::isfinite(tau_cmd(i)))
        return Fail(SimulationStatus::kNonFinite, t, "non-finite torque");
    }
    result_.t_end = t;
    if (observers_.empty()) return true;  // nobody reads the record
    FillRecord(t, x, dxdt, tau_cmd, tau, s);
    bool done = false;
    for (Observer* o : observers_) {
      o->Observe(record_);
      done = done || o->Done();
    }
    return !done || Fail(SimulationStatus::kStopped, t, "stopped by an observer");
  }

  void FillRecord(double t, const State& x, const State& dxdt, const Vec& tau_cmd, const Vec& tau,
                  const Vec* s) {
    StepRecord& r = record_;  // sized once; filled joint by joint
    const ReferenceSample& ref = ReferenceAt(t);
    const Vec& d = DisturbanceAt(t);
    const SlidingSurface& surface = loop_.controller->surface();
    r.t = t;
    for (int i = 0; i < n_; ++i) {
      r.q(i) = x[i];
      r.qdot(i) = x[n_ + i];
      r.ref.q(i) = ref.q(i);
      r.ref.qdot(i) = ref.qdot(i);
      r.ref.qddot(i) = ref.qddot(i);
      r.e(i) = r.q(i) - ref.q(i);
      r.edot(i) = r.qdot(i) - ref.qdot(i);
      r.s(i) = s ? (*s)(i) : surface.s(i, r.e(i), r.edot(i));
      r.tau_cmd(i) = tau_cmd(i);
      r.tau(i) = tau(i);
      r.disturbance(i) = d(i);
      r.qddot(i) = dxdt[n_ + i];
    }
  }

  // The law at (t, x), where it sees the true state: its output, the
  // applied torque and dx/dt there (the first RK4 stage of the next step).
  struct PointControl {
    ControlOutput u;
    Vec tau;
  };
  PointControl ControlAt(double t, const State& x, State& dxdt) {
    const Vec q = Joints(x, 0, n_), qdot = Joints(x, n_, n_);
    PointControl p{Control(t, q, qdot), {}};
    p.tau = loop_.torque_limit.Apply(p.u.tau);
    if (engine_) {
      LoadEngine(t, x, p.tau, dxdt);
    } else {
      Derivative(t, q, qdot, p.tau, dxdt);
    }
    return p;
  }

  // Observes the adaptive loop at an accepted point (t, x), where the law
  // sees the true state, and leaves dx/dt there in `dxdt`.
  bool ObserveContinuous(double t, const State& x, State& dxdt) {
    const PointControl p = ControlAt(t, x, dxdt);
    return Observe(t, x, dxdt, p.u.tau, p.tau, &p.u.s);
  }

  // Advances x over [t, t + h] from the law `p` and dx/dt `dxdt` at (t, x),
  // pooling the torques of the pieces it keeps; a piece whose stages do not
  // resolve the law is taken again as two halves while `halvings` is below
  // kMaxHalvings and the run's halving work lasts.
  void AdvanceResolved(odeint::runge_kutta4<State>& stepper, State& x, double t, double h,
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
  void RunFixed(State& x) {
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

  void RunAdaptive(State& x) {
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

  // Measurement (q, q̇) = true state plus seeded white noise.
  void AddNoise(Vec& q, Vec& qdot) {
    for (int i = 0; i < opt_.noise_sigma_q.size(); ++i)
      q(i) += opt_.noise_sigma_q(i) * rng_.Normal();
    for (int i = 0; i < opt_.noise_sigma_qdot.size(); ++i) {
      qdot(i) += opt_.noise_sigma_qdot(i) * rng_.Normal();
    }
  }

  // The law on the measurement at sample instant t; without noise its s is
  // the observed one. The torque it gives is applied SwitchOffset() later
  // (now, unless the delay has a fractional part). Leaves dx/dt at (t, x)
  // under the torque applied now in `dxdt`.
  bool SampleAndObserve(double t, const State& x, State& dxdt) {
    if (switch_pending_) Switch();  // the last interval ended before its switch
    Vec qm = Joints(x, 0, n_), qdotm = Joints(x, n_, n_);
    AddNoise(qm, qdotm);
    hardware_->Measure(qm, qdotm);
    const ControlOutput u = Control(t, qm, qdotm);
    Assign(held_cmd_, u.tau);
    Assign(next_tau_, hardware_->Actuate(u.tau, loop_.torque_limit));
    switch_pending_ = true;
    if (hardware_->SwitchOffset() == 0.0) Switch();
    HeldDerivative(t, x, dxdt);
    const bool exact = noiseless_ && opt_.hardware.Ideal();  // the law saw the true state
    return Observe(t, x, dxdt, held_cmd_, held_tau_, exact ? &u.s : nullptr);
  }

  void Switch() {
    Assign(held_tau_, next_tau_);
    switch_pending_ = false;
  }

  // Observes between sample instants under the held torque; leaves dx/dt.
  bool ObserveHeld(double t, const State& x, State& dxdt) {
    HeldDerivative(t, x, dxdt);
    return Observe(t, x, dxdt, held_cmd_, held_tau_);
  }

  // One substep [a, a + h] under the held torque. A pending switch inside it
  // splits it there; one at its end (to rounding) happens before the end is
  // observed, so that an observation shows the torque applied from then on.
  // The observation grid stays the same.
  void AdvanceHeld(odeint::runge_kutta4<State>& stepper, State& x, State& dxdt, double a, double h,
                   double t_switch) {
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

  void RunSampled(State& x) {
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

  const ClosedLoop& loop_;
  const SimulationOptions& opt_;
  const std::vector<Observer*>& observers_;
  const int n_;           ///< joints
  const bool noiseless_;  ///< the measurement is the true state
  Rng rng_;
  bool held_ = false;
  Vec held_cmd_, held_tau_;  ///< commanded and applied τ of the current sample
  Vec next_tau_;             ///< the τ applied from the switch on
  bool switch_pending_ = false;
  std::optional<ControllerHardware> hardware_;        ///< sampled runs
  std::unique_ptr<ManipulatorData> plant_data_;       ///< the plant's workspace
  std::unique_ptr<ManipulatorData> controller_data_;  ///< the nominal model's workspace
  std::unique_ptr<PlantStepper>
      engine_;  ///< the plant in loop_.engine (null: odeint integrates it)
  InstantCache<ReferenceSample> reference_;
  InstantCache<Vec> disturbance_;
  StepRecord record_;
  SimulationResult result_;

  // The commanded and applied torques of one RK4 step: each piece's stages
  // (Rhs adds stages 2 to 4), and the mean over the pieces kept, each
  // weighted 1, 2, 2, 1 (classical RK4) and by its duration.
  struct StepMean {
    Vec cmd, tau;  ///< the step's means, after Finish
    std::array<Vec, 4> stage_cmd, stage_tau;
    int stage = 0, stages = 1;  ///< stages: 4 when averaged, 1 (the start) when not
    void Start(int n) {
      cmd_sum_.setZero(n);
      tau_sum_.setZero(n);
      duration_ = 0.0;
      step_pieces_ = 0;
    }
    void StartPiece(const Vec& c, const Vec& t) {
      Assign(stage_cmd[0], c);
      Assign(stage_tau[0], t);
      stage = 1;
    }
    void Add(const Vec& c, const Vec& t) {
      if (stage == 0 || stage >= stages) return;  // not in a fixed RK4 step
      Assign(stage_cmd[stage], c);
      Assign(stage_tau[stage], t);
      ++stage;
    }
    bool PieceResolved(double scale) const {
      return stages == 1 || StagesResolve(stage_tau, scale);
    }
    void KeepPiece(double h) {
      Assign(cmd, Mean(stage_cmd));
      Assign(tau, Mean(stage_tau));
      cmd_sum_ += h * cmd;
      tau_sum_ += h * tau;
      duration_ += h;
      ++step_pieces_;
      stage = 0;
    }
    // The means over the pieces kept; a step kept whole is its own mean.
    int step_pieces() const { return step_pieces_; }
    void Finish() {
      if (step_pieces_ == 1) return;
      Assign(cmd, cmd_sum_ / duration_);
      Assign(tau, tau_sum_ / duration_);
    }

   private:
    Vec Mean(const std::array<Vec, 4>& v) const {
      if (stages == 1) return v[0];
      return (v[0] + 2.0 * (v[1] + v[2]) + v[3]) / 6.0;
    }
    Vec cmd_sum_, tau_sum_;
    double duration_ = 0.0;
    int step_pieces_ = 0;
  };
  StepMean step_mean_;
  std::int64_t halving_work_left_ = 0;       ///< RK4 steps halving may still spend
  double torque_scale_ = kTorqueScaleFloor;  ///< the largest |τ| at a piece's start so far
};

}  // namespace

namespace {

// Sampled: the law and the observations ask q_d at the observation instants
// of the schedule.
TimeGrid SampledInstants(const SimulationOptions& options) {
  const SampledSchedule schedule = SampledScheduleOf(options);
  TimeGrid grid;
  grid.spacing = schedule.period / schedule.substeps;
  for (std::int64_t k = 0; k < schedule.samples; ++k) {  // as RunSampled computes them
    const SampledSchedule::Interval interval = schedule.Sample(k);
    grid.instants.push_back(interval.t0);
    for (int j = 0; j + 1 < schedule.substeps; ++j) {
      grid.instants.push_back(schedule.SubstepEnd(interval, j));
    }
  }
  grid.instants.push_back(options.horizon);
  return grid;
}

// Continuous fixed-step RK4: each step's start, midpoint and end.
TimeGrid Rk4Instants(const SimulationOptions& options) {
  const auto [steps, h] = FixedStepOf(options);
  TimeGrid grid;
  grid.spacing = h / 2.0;
  grid.instants.push_back(0.0);
  for (std::int64_t k = 0; k < steps; ++k) {  // as RunFixed and odeint compute them
    const double t = k * h;
    grid.instants.push_back(t + kMidStage * h);
    grid.instants.push_back(t + kEndStage * h);
    grid.instants.push_back((k + 1) * h);
  }
  return grid;
}

}  // namespace

TimeGrid ReferenceInstants(const SimulationOptions& options) {
  if (options.implementation == Implementation::kSampled) return SampledInstants(options);
  if (options.method == IntegratorMethod::kRk4) return Rk4Instants(options);
  return {};
}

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
    case SimulationStatus::kStopped:
      return "stopped";
  }
  return "unknown";
}

SimulationResult Simulate(const ClosedLoop& loop, const SimulationOptions& options,
                          const std::vector<Observer*>& observers) {
  loop.Validate();
  options.Validate();
  if (loop.dof() < 1 || loop.dof() > kMaxDof) {
    throw InvalidArgument("plant", std::to_string(loop.dof()) + " joints; 1 to " +
                                       std::to_string(kMaxDof) + " are supported");
  }
  if (loop.engine && options.implementation == Implementation::kContinuous &&
      options.method == IntegratorMethod::kDopri5) {
    throw InvalidArgument("simulation.integrator.method",
                          "dopri5 cannot drive the " + loop.engine->name() +
                              " plant engine, which steps at a fixed h; use rk4 or the sampled "
                              "implementation");
  }
  return Run(loop, options, observers).Execute();
}

}  // namespace tsm
