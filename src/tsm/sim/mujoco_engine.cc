#include "tsm/sim/mujoco_engine.h"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>

#include "tsm/common/error.h"
#include "tsm/model/frictional_manipulator.h"

namespace tsm {
namespace {

// The name the model's text has in MuJoCo's virtual file system.
constexpr char kVfsName[] = "tsm_model.xml";

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw InvalidArgument("file", source + ": " + what);
}

std::string Numbers(std::initializer_list<double> values) {
  std::ostringstream out;
  out.precision(17);
  for (double v : values) out << (out.tellp() > 0 ? " " : "") << v;
  return out.str();
}

// Principal axes (a rotation) and moments of a body's inertia about its
// centre of mass, as MuJoCo stores them.
struct Principal {
  Eigen::Quaterniond quat;
  Eigen::Vector3d moments;
};
Principal PrincipalAxes(const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);  // a rotation
  return {Eigen::Quaterniond(axes), eig.eigenvalues()};
}

// MJCF of the model's chain (tsm/model/urdf_chain.h): one body per moving
// joint, nested, with its pose, hinge and lumped inertial, and nothing else
// (no geometry, so no mesh is ever opened). njmax = nconmax = 0: without
// limits and contacts there are no constraints, and the default sizes make
// mjData megabytes large.
std::string Mjcf(const UrdfManipulator& model, const MujocoOptions& options) {
  tinyxml2::XMLDocument doc;
  tinyxml2::XMLElement* root = doc.NewElement("mujoco");
  doc.InsertEndChild(root);
  root->SetAttribute("model", model.urdf_chain().robot.c_str());
  tinyxml2::XMLElement* compiler = root->InsertNewChildElement("compiler");
  compiler->SetAttribute("angle", "radian");
  compiler->SetAttribute("inertiafromgeom", "false");
  compiler->SetAttribute("balanceinertia", options.balance_inertia ? "true" : "false");
  compiler->SetAttribute("boundmass", Numbers({options.bound_mass}).c_str());
  compiler->SetAttribute("boundinertia", Numbers({options.bound_inertia}).c_str());
  tinyxml2::XMLElement* size = root->InsertNewChildElement("size");
  size->SetAttribute("njmax", 0);
  size->SetAttribute("nconmax", 0);
  tinyxml2::XMLElement* parent = root->InsertNewChildElement("worldbody");
  for (const UrdfBody& b : model.urdf_chain().bodies) {
    tinyxml2::XMLElement* body = parent->InsertNewChildElement("body");
    body->SetAttribute("name", b.link.c_str());
    const Eigen::Quaterniond q(b.rotation);
    const Eigen::Vector3d& p = b.translation;
    body->SetAttribute("pos", Numbers({p(0), p(1), p(2)}).c_str());
    body->SetAttribute("quat", Numbers({q.w(), q.x(), q.y(), q.z()}).c_str());
    tinyxml2::XMLElement* joint = body->InsertNewChildElement("joint");
    joint->SetAttribute("name", b.joint.c_str());
    joint->SetAttribute("type", "hinge");
    joint->SetAttribute("axis", Numbers({b.axis(0), b.axis(1), b.axis(2)}).c_str());
    const Principal pa = PrincipalAxes(b.inertia);
    tinyxml2::XMLElement* inertial = body->InsertNewChildElement("inertial");
    inertial->SetAttribute("pos", Numbers({b.com(0), b.com(1), b.com(2)}).c_str());
    inertial->SetAttribute("quat",
                           Numbers({pa.quat.w(), pa.quat.x(), pa.quat.y(), pa.quat.z()}).c_str());
    inertial->SetAttribute("mass", Numbers({b.mass}).c_str());
    inertial->SetAttribute("diaginertia",
                           Numbers({std::max(0.0, pa.moments(0)), std::max(0.0, pa.moments(1)),
                                    std::max(0.0, pa.moments(2))})
                               .c_str());
    parent = body;
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

// Compiles MJCF text from memory. mj_loadXML keeps global parser state, so
// one compilation at a time.
ModelPtr Compile(const std::string& xml, const std::string& source) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  auto vfs = std::make_unique<mjVFS>();  // megabytes: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kVfsName, static_cast<int>(xml.size())) != 0) {
    Fail(source, "MuJoCo's virtual file system refused the model's text");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kVfsName)], xml.data(), xml.size());
  std::array<char, 1000> error{};
  ModelPtr m(mj_loadXML(kVfsName, vfs.get(), error.data(), static_cast<int>(error.size())));
  mj_deleteVFS(vfs.get());
  if (!m) {
    std::string reason(error.data());
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    Fail(source, "MuJoCo cannot compile it: " + reason +
                     " (see the engine options balance_inertia, bound_mass, bound_inertia)");
  }
  return m;
}

// Chain joint index of each MuJoCo joint, by name; refuses joints that are
// not the chain's and chain joints MuJoCo lacks.
std::vector<int> ChainIndexOfJoints(const mjModel& m, const UrdfManipulator& model) {
  const std::vector<JointInfo>& joints = model.joints();
  const std::string chain = "the chain from link '" + model.options().base_link + "' to link '" +
                            model.options().tip_link + "'";
  std::vector<int> index(m.njnt, -1);
  for (int j = 0; j < m.njnt; ++j) {
    const char* name = mj_id2name(&m, mjOBJ_JOINT, j);
    const std::string joint = name ? name : "";
    for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
      if (joints[i].name == joint) index[j] = i;
    }
    if (index[j] < 0 || m.jnt_type[j] != mjJNT_HINGE) {
      Fail(model.source(), "MuJoCo makes a moving joint '" + joint + "' that is not on " + chain +
                               " (the engine simulates the chain only)");
    }
  }
  for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
    if (std::find(index.begin(), index.end(), i) == index.end()) {
      Fail(model.source(), "MuJoCo's model lacks joint '" + joints[i].name + "' of " + chain);
    }
  }
  return index;
}

// Gives body b the mass m, centre of mass c and inertia about c of `link`,
// by its principal axes as MuJoCo stores them.
void SetBodyInertia(mjModel& m, int b, const KDL::RigidBodyInertia& link) {
  const double mass = link.getMass();
  const KDL::Vector c = link.getCOG();
  const KDL::RotationalInertia& io = link.getRotationalInertia();  // about the frame origin
  Eigen::Matrix3d ic = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(io.data);
  const Eigen::Vector3d cv(c.x(), c.y(), c.z());
  ic -= mass * (cv.squaredNorm() * Eigen::Matrix3d::Identity() - cv * cv.transpose());
  const Principal pa = PrincipalAxes(ic);
  m.body_mass[b] = mass;
  for (int k = 0; k < 3; ++k) {
    m.body_ipos[3 * b + k] = cv(k);
    m.body_inertia[3 * b + k] = pa.moments(k);
  }
  const double wxyz[4] = {pa.quat.w(), pa.quat.x(), pa.quat.y(), pa.quat.z()};
  std::copy(wxyz, wxyz + 4, m.body_iquat + 4 * b);
}

// The options MuJoCo takes from the URDF or its defaults that the model does
// not have.
void SetPhysics(mjModel& m, const UrdfManipulator& model, const MujocoOptions& options,
                const std::vector<int>& chain_index) {
  m.opt.timestep = options.timestep;
  m.opt.integrator = mjINT_RK4;
  for (int k = 0; k < 3; ++k) m.opt.gravity[k] = model.gravity()(k);
  m.opt.disableflags |= mjDSBL_LIMIT | mjDSBL_CONTACT;
  for (int j = 0; j < m.njnt; ++j) {
    const int dof = m.jnt_dofadr[j];
    m.jnt_stiffness[j] = 0.0;
    m.dof_damping[dof] = 0.0;
    m.dof_frictionloss[dof] = 0.0;
    m.dof_armature[dof] = model.joint_inertia()(chain_index[j]);
  }
}

// Each body of the generated model is one chain joint's: its KDL segment
// holds the (scaled) lumped inertia in the body's frame.
void SetInertials(mjModel& m, const UrdfManipulator& model, const MujocoOptions& options,
                  const std::vector<int>& chain_index) {
  for (int j = 0; j < m.njnt; ++j) {
    const int b = m.jnt_bodyid[j], i = chain_index[j];
    if (options.inertials == MujocoInertials::kModel) {
      SetBodyInertia(m, b, model.chain().getSegment(static_cast<unsigned>(i)).getInertia());
    } else {
      const double factor = model.link_scale()(i);
      m.body_mass[b] *= factor;
      for (int k = 0; k < 3; ++k) m.body_inertia[3 * b + k] *= factor;
    }
  }
}

class MujocoStepper;

// The stepper whose mj_forward or mj_RungeKutta runs on this thread: the
// passive-force callback is one global of MuJoCo's, called at every stage.
thread_local MujocoStepper* active_stepper = nullptr;

class MujocoStepper final : public PlantStepper {
 public:
  MujocoStepper(const MujocoEngine& engine, double step)
      : engine_(engine),
        model_(&engine.model()),
        data_(mj_makeData(model_)),
        n_(engine.dof()),
        q_(Vec::Zero(n_)),
        qdot_(Vec::Zero(n_)),
        qddot_(Vec::Zero(n_)),
        stage_torque_(Vec::Zero(n_)),
        stage_acceleration_(Vec::Zero(n_)) {
    if (!data_) throw std::bad_alloc();
    static std::once_flag installed;
    std::call_once(installed, [] { mjcb_passive = &MujocoStepper::Passive; });
    Retime(step);
  }

  void SetStageForce(StageForce force) override { stage_force_ = std::move(force); }

  void SetState(const Vec& q, const Vec& qdot) override {
    for (int i = 0; i < n_; ++i) {
      data_->qpos[engine_.qpos_address(i)] = q(i);
      data_->qvel[engine_.dof_address(i)] = qdot(i);
    }
    q_ = q;
    qdot_ = qdot;
  }

  const Vec& Load(double t, const Vec& force) override {
    mjtNum* applied = data_->qfrc_applied;
    for (int i = 0; i < n_; ++i) applied[engine_.dof_address(i)] = force(i);
    data_->time = t;
    const Active active(this);
    mj_forwardSkip(model_, data_.get(), mjSTAGE_NONE, /*skipsensor=*/1);
    for (int i = 0; i < n_; ++i) qddot_(i) = data_->qacc[engine_.dof_address(i)];
    return qddot_;
  }

  // mj_step without its checks, which reset the state on a value beyond
  // 1e10 or NaN (the simulator reports those as statuses instead): RK4 from
  // the qacc of the Load; its stages call the passive callback at their
  // time and state.
  void Step(double h) override {
    Retime(h);
    {
      const Active active(this);
      mj_RungeKutta(model_, data_.get(), 4);
    }
    for (int i = 0; i < n_; ++i) {
      q_(i) = data_->qpos[engine_.qpos_address(i)];
      qdot_(i) = data_->qvel[engine_.dof_address(i)];
    }
  }

  const Vec& q() const override { return q_; }
  const Vec& qdot() const override { return qdot_; }

 private:
  // The model stepping by h: the current one if its timestep is h, else the
  // shared model if its is, else the run's own copy retimed (timestep is the
  // only field of mjModel a run changes). Within 1e-9 relative counts as
  // equal, so that the rounding of a sampled run's substeps does not retime.
  void Retime(double h) {
    const auto fits = [h](const mjModel& m) { return std::fabs(h - m.opt.timestep) <= 1e-9 * h; };
    if (fits(*model_)) return;
    if (fits(engine_.model())) {
      model_ = &engine_.model();
      return;
    }
    if (!own_) own_.reset(mj_copyModel(nullptr, &engine_.model()));
    if (!own_) throw std::bad_alloc();
    own_->opt.timestep = h;
    model_ = own_.get();
  }

  // Marks the stepper active on this thread for one MuJoCo call.
  struct Active {
    explicit Active(MujocoStepper* s) { active_stepper = s; }
    ~Active() { active_stepper = nullptr; }
    Active(const Active&) = delete;
    Active& operator=(const Active&) = delete;
  };

  // mjcb_passive: adds the active stepper's stage force at the stage's
  // (time, qpos, qvel) to qfrc_passive; M(q) (for the acceleration-level
  // part) is the stage's, computed before the passive forces.
  static void Passive(const mjModel* m, mjData* d) {
    MujocoStepper* self = active_stepper;
    if (!self || self->data_.get() != d || !self->stage_force_) return;
    const MujocoEngine& e = self->engine_;
    for (int i = 0; i < self->n_; ++i) {
      self->stage_q_(i) = d->qpos[e.qpos_address(i)];
      self->stage_qdot_(i) = d->qvel[e.dof_address(i)];
    }
    self->stage_torque_.setZero();
    self->stage_acceleration_.setZero();
    self->stage_force_(d->time, self->stage_q_, self->stage_qdot_, self->stage_torque_,
                       self->stage_acceleration_);
    std::array<mjtNum, kMaxDof> a{}, ma{};
    for (int i = 0; i < self->n_; ++i) a[e.dof_address(i)] = self->stage_acceleration_(i);
    mj_mulM(m, d, ma.data(), a.data());
    for (int i = 0; i < self->n_; ++i) {
      const int v = e.dof_address(i);
      d->qfrc_passive[v] += self->stage_torque_(i) + ma[v];
    }
  }

  const MujocoEngine& engine_;
  const mjModel* model_;  ///< the shared model, or own_
  ModelPtr own_;
  DataPtr data_;
  const int n_;
  Vec q_, qdot_, qddot_;
  StageForce stage_force_;
  Vec stage_q_ = Vec::Zero(n_), stage_qdot_ = Vec::Zero(n_);  ///< the stage's state
  Vec stage_torque_, stage_acceleration_;                     ///< the stage force's parts
};

}  // namespace

void MujocoOptions::Validate() const {
  RequireGreater("timestep", timestep, 0.0);
  RequireAtLeast("bound_mass", bound_mass, 0.0);
  RequireAtLeast("bound_inertia", bound_inertia, 0.0);
}

struct MujocoEngine::Compiled {
  Compiled() = default;
  Compiled(const Compiled&) = delete;
  Compiled& operator=(const Compiled&) = delete;
  ~Compiled() { mj_deleteModel(model); }
  std::string mjcf;
  mjModel* model = nullptr;      ///< owned
  std::vector<int> chain_index;  ///< chain joint of each MuJoCo joint
};

MujocoEngine::MujocoEngine(const UrdfManipulator& model, const MujocoOptions& options)
    : MujocoEngine(
          [&] {
            options.Validate();
            auto c = std::make_shared<Compiled>();
            c->mjcf = Mjcf(model, options);
            c->model = Compile(c->mjcf, model.source()).release();
            c->chain_index = ChainIndexOfJoints(*c->model, model);
            return std::shared_ptr<const Compiled>(std::move(c));
          }(),
          model, options) {}

MujocoEngine::MujocoEngine(std::shared_ptr<const Compiled> compiled, const UrdfManipulator& model,
                           const MujocoOptions& options)
    : compiled_(std::move(compiled)), options_(options) {
  ModelPtr m(mj_copyModel(nullptr, compiled_->model));
  if (!m) throw std::bad_alloc();
  const std::vector<int>& chain_index = compiled_->chain_index;
  SetPhysics(*m, model, options, chain_index);
  SetInertials(*m, model, options, chain_index);
  {
    const DataPtr d(mj_makeData(m.get()));
    if (!d) throw std::bad_alloc();
    mj_setConst(m.get(), d.get());  // subtree masses and the like, from the inertials set
  }
  qpos_address_.assign(model.dof(), -1);
  dof_address_.assign(model.dof(), -1);
  for (int j = 0; j < m->njnt; ++j) {
    qpos_address_[chain_index[j]] = m->jnt_qposadr[j];
    dof_address_[chain_index[j]] = m->jnt_dofadr[j];
  }
  model_ = m.release();
}

MujocoEngine::~MujocoEngine() { mj_deleteModel(model_); }

std::unique_ptr<PlantStepper> MujocoEngine::CreateStepper(double step) const {
  return std::make_unique<MujocoStepper>(*this, step);
}

std::shared_ptr<const PlantEngine> MujocoEngine::ForPlant(const Manipulator& plant) const {
  // The rigid part: a plant's friction is the simulator's stage force.
  const auto* urdf = dynamic_cast<const UrdfManipulator*>(&RigidPart(plant));
  if (!urdf) {
    throw InvalidArgument(
        "engine", "the mujoco engine needs a \"urdf\" plant model, not \"" + plant.name() + "\"");
  }
  // The MJCF holds the chain's structure and unscaled inertials: equal text,
  // the same compiled model (SetInertials then puts in the plant's own).
  if (Mjcf(*urdf, options_) == compiled_->mjcf) {
    return std::shared_ptr<const MujocoEngine>(new MujocoEngine(compiled_, *urdf, options_));
  }
  return std::make_shared<const MujocoEngine>(*urdf, options_);
}

}  // namespace tsm
