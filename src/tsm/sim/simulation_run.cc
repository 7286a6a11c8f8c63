#include "tsm/sim/simulation_run.h"

#include "tsm/model/frictional_manipulator.h"
#include "tsm/sim/sample_schedule.h"

namespace tsm::sim_internal {

Run::Run(const ClosedLoop& loop, const SimulationOptions& options,
         const std::vector<Observer*>& observers)
    : loop_(loop),
      opt_(options),
      observers_(observers),
      n_(loop.dof()),
      exact_(options.noise_sigma_q.size() == 0 && options.noise_sigma_qdot.size() == 0 &&
             options.hardware.Ideal()),
      rng_(options.noise_seed, /*stream=*/0x6d656173ULL),
      plant_data_(loop.plant->CreateData()),
      controller_data_(loop.controller->CreateData()),
      engine_(loop.engine ? loop.engine->CreateStepper(UsualStep(options)) : nullptr) {
  for (Vec* v : {&record_.q, &record_.qdot, &record_.ref.q, &record_.ref.qdot, &record_.ref.qddot,
                 &record_.e, &record_.edot, &record_.s, &record_.tau_cmd, &record_.tau,
                 &record_.disturbance, &record_.qddot, &stage_q_, &stage_qdot_}) {
    v->resize(n_);
  }
}

SimulationResult Run::Execute() {
  State x(n_);
  for (int i = 0; i < n_; ++i) {
    x[i] = loop_.q0(i);
    x[n_ + i] = loop_.qdot0(i);
  }
  if (engine_) {
    // The engine integrates the rigid plant: its friction is a stage force.
    const auto* friction = dynamic_cast<const FrictionalManipulator*>(loop_.plant.get());
    engine_->SetStageForce(
        [this, friction](double t, const Vec&, const Vec& qdot, Vec& torque, Vec& acc) {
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

}  // namespace tsm::sim_internal
