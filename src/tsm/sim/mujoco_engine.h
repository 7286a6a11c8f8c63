#pragma once
// MuJoCo as the plant engine (library tsm::mujoco): MuJoCo compiles the
// chain of a UrdfManipulator (tsm/model/urdf_chain.h: the bodies the own
// engine simulates, side branches lumped in, generated as MJCF with no
// geometry, so a URDF's meshes are never opened) and integrates the plant
// with its own RK4 and its own recursive dynamics, while the controller
// keeps its KDL nominal model. The applied torque enters as qfrc_applied,
// held over a step; the stage force (the disturbance) is added to
// qfrc_passive by MuJoCo's passive-force callback at every RK4 stage (see
// tsm/sim/plant_engine.h).
//
// The compiled model has MuJoCo's RK4 integrator, the model's gravity, no
// joint limits, contacts, damping, friction loss or stiffness, and armature
// = the model's joint_inertia (reflected actuator inertia). A step is
// mj_forward + mj_RungeKutta, i.e. mj_step without its checks, which would
// reset the state at a value beyond 1e10 or NaN where the simulator reports
// a status. MuJoCo's passive-force callback (mjcb_passive) is set by this
// engine; it does nothing outside an engine's step.
#include <memory>
#include <string>
#include <vector>

#include "tsm/model/urdf_manipulator.h"
#include "tsm/sim/plant_engine.h"

typedef struct mjModel_ mjModel;  // <mujoco/mujoco.h>, kept out of this header

namespace tsm {

/// Where the bodies' masses and inertias come from.
enum class MujocoInertials {
  /// The model's: after compiling, each body gets the mass, centre of mass
  /// and inertia of its lumped links in the (scaled) KDL chain, so MuJoCo
  /// simulates exactly the model the URDF describes. The compiler fixes
  /// below then only get the model past MuJoCo's checks.
  kModel,
  /// The inertials as MuJoCo's compiler leaves them, times link_scale: the
  /// compiler fixes change them (balanced principal inertias, the mass and
  /// inertia bounds raising massless bodies).
  kCompiled,
};

struct MujocoOptions {
  /// Step [s] the shared model is compiled with; a run whose step differs
  /// (by more than 1e-9 relative, which the rounding of a sampled run's
  /// substeps does not) steps a copy of its own: keep it the usual h.
  double timestep = 1e-3;
  /// MuJoCo refuses a moving body whose principal inertias fail the
  /// triangle inequality A + B >= C; balanceinertia replaces them by their
  /// mean (e.g. the PUMA 560's link 3).
  bool balance_inertia = true;
  /// MuJoCo refuses a moving body lighter than 1e-15 kg or with a principal
  /// inertia below it; these raise every mass and principal inertia to at
  /// least the bound (e.g. the PUMA 560's massless link 1). [kg], [kg·m²]
  double bound_mass = 1e-6;
  double bound_inertia = 1e-9;
  MujocoInertials inertials = MujocoInertials::kModel;

  /// Throws InvalidArgument naming the offending option.
  void Validate() const;
};

class MujocoEngine final : public PlantEngine {
 public:
  /// Compiles `model`'s chain. Throws InvalidArgument naming the URDF's
  /// source when MuJoCo cannot compile it (quoting MuJoCo), and for invalid
  /// options.
  explicit MujocoEngine(const UrdfManipulator& model, const MujocoOptions& options = {});
  ~MujocoEngine() override;
  MujocoEngine(const MujocoEngine&) = delete;
  MujocoEngine& operator=(const MujocoEngine&) = delete;

  int dof() const override { return static_cast<int>(qpos_address_.size()); }
  std::string name() const override { return "mujoco"; }
  std::unique_ptr<PlantStepper> CreateStepper(double step) const override;
  /// A MuJoCo engine with the same options for `plant`, which must be a
  /// UrdfManipulator. A plant of the same chain (a robustness sample's, with
  /// scaled links) gets a copy of this engine's compiled model with its own
  /// inertials and armature: no second compilation.
  std::shared_ptr<const PlantEngine> ForPlant(const Manipulator& plant) const override;
  const MujocoOptions& options() const { return options_; }

  /// The compiled model (immutable; shared by every run).
  const mjModel& model() const { return *model_; }
  /// Where chain joint i is in MuJoCo's qpos and in its dofs (qvel, qacc, qfrc_*).
  int qpos_address(int joint) const { return qpos_address_[joint]; }
  int dof_address(int joint) const { return dof_address_[joint]; }

 private:
  struct Compiled;  // the MJCF text and its compiled model, before any inertial is set
  MujocoEngine(std::shared_ptr<const Compiled> compiled, const UrdfManipulator& model,
               const MujocoOptions& options);

  std::shared_ptr<const Compiled> compiled_;  ///< shared with the engines ForPlant makes
  mjModel* model_ = nullptr;
  MujocoOptions options_;
  std::vector<int> qpos_address_, dof_address_;
};

}  // namespace tsm
