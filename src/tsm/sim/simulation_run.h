#pragma once
// One simulation run (internal to the simulator): the class that owns a
// run's scratch state, with the machinery its drivers share (the right-hand
// side, the plant engine's load and step, the health check, observation).
// Execute() (simulation_run.cc) dispatches to one of three drivers, each a
// member defined in a file of its own: RunFixed (fixed_step_driver.cc),
// RunAdaptive (adaptive_driver.cc) and RunSampled (sampled_driver.cc).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/sim/instant_cache.h"
#include "tsm/sim/integrator_state.h"
#include "tsm/sim/simulator.h"
#include "tsm/sim/stage_resolution.h"

namespace tsm::sim_internal {

namespace odeint = boost::numeric::odeint;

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

// One run of an n-joint loop: owns the scratch state (the plant's and the
// controller's workspaces among it); the loop and options are read-only.
class Run {
 public:
  Run(const ClosedLoop& loop, const SimulationOptions& options,
      const std::vector<Observer*>& observers);

  SimulationResult Execute();

 private:
  const ReferenceSample& ReferenceAt(double t) {
    return reference_.At(
        t, [this](double s, ReferenceSample& r) { loop_.reference->EvaluateInto(s, r); });
  }

  const Vec& DisturbanceAt(double t) {
    return disturbance_.At(t,
                           [this](double s, Vec& d) { loop_.disturbance.EvaluateInto(s, n_, d); });
  }

  // The law at (t, q, q̇): the commanded τ and s of eq. (24), (13).
  ControlOutput Control(double t, const Vec& q, const Vec& qdot) {
    return loop_.controller->Compute(q, qdot, ReferenceAt(t), *controller_data_);
  }

  // dx/dt = [q̇; q̈] at (t, x) under the applied torque τ: the plant reads q
  // and q̇ in x and writes q̈ into dx/dt, so a stage copies no joint vector.
  void Derivative(double t, const State& x, const Vec& tau, State& dxdt) {
    loop_.PlantAccelerationInto(JointsAt(x, 0, n_), JointsAt(x, n_, n_), tau, DisturbanceAt(t),
                                *plant_data_, JointsAt(dxdt, n_, n_));
    // q̇ by a jump into scalar copies: a loop over the n_ entries here makes a
    // sampled run 3 % slower (the PaperPlant benchmark).
    CopyEntries(x.data() + n_, n_, dxdt.data());
  }

  // The continuous right-hand side: the law at each stage.
  void Rhs(const State& x, State& dxdt, double t) {
    LoadJoints(x, 0, stage_q_);
    LoadJoints(x, n_, stage_qdot_);
    const ControlOutput u = Control(t, stage_q_, stage_qdot_);
    const Vec tau = loop_.torque_limit.Apply(u.tau);
    step_mean_.Add(u.tau, tau);
    Derivative(t, x, tau, dxdt);
  }

  auto System() {
    return [this](const State& x, State& dxdt, double t) { Rhs(x, dxdt, t); };
  }
  // A sampled run's right-hand side, under the held torque: a system of its
  // own, so that its stages hold nothing of the law's.
  auto HeldSystem() {
    return [this](const State& x, State& dxdt, double t) { Derivative(t, x, held_tau_, dxdt); };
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

  // One step of h from t: the engine's under its load, or RK4 from dx/dt at
  // t, under the held torque (sampled) or the law at each stage.
  void Advance(odeint::runge_kutta4<State>& rk4, State& x, const State& dxdt, double t, double h) {
    if (engine_) {
      engine_->Step(h);
      for (int i = 0; i < n_; ++i) {
        x[i] = engine_->q()(i);
        x[n_ + i] = engine_->qdot()(i);
      }
    } else if (held_) {
      rk4.do_step(HeldSystem(), x, dxdt, t, h);
    } else {
      rk4.do_step(System(), x, dxdt, t, h);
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
      Derivative(t, x, p.tau, dxdt);
    }
    return p;
  }

  // The drivers, each defined in its own file with the helpers only it
  // calls. Those helpers are inline (and defined in that one file, the only
  // one that calls them), so that the compiler may fold them into the
  // driver's loop like the shared machinery above.

  // The continuous fixed-step driver and its step (fixed_step_driver.cc).
  inline void AdvanceResolved(odeint::runge_kutta4<State>& stepper, State& x, double t, double h,
                              const PointControl& p, const State& dxdt, int halvings);
  void RunFixed(State& x);

  // The adaptive (dopri5) driver and its observation (adaptive_driver.cc).
  inline bool ObserveContinuous(double t, const State& x, State& dxdt);
  void RunAdaptive(State& x);

  // The sampled driver: measurement, hold and switch (sampled_driver.cc).
  inline void HeldDerivative(double t, const State& x, State& dxdt);
  inline void AddNoise(Vec& q, Vec& qdot);
  inline bool SampleAndObserve(double t, const State& x, State& dxdt);
  inline void Switch();
  inline bool ObserveHeld(double t, const State& x, State& dxdt);
  inline void AdvanceHeld(odeint::runge_kutta4<State>& stepper, State& x, State& dxdt, double a,
                          double h, double t_switch);
  void RunSampled(State& x);

  const ClosedLoop& loop_;
  const SimulationOptions& opt_;
  const std::vector<Observer*>& observers_;
  const int n_;       ///< joints
  const bool exact_;  ///< sampled: the law sees the true state (no noise, ideal hardware)
  Rng rng_;
  bool held_ = false;
  Vec held_cmd_, held_tau_;   ///< commanded and applied τ of the current sample
  Vec next_tau_;              ///< the τ applied from the switch on
  Vec stage_q_, stage_qdot_;  ///< the law's input at a continuous stage, sized n once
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

}  // namespace tsm::sim_internal
