#include "tsm/model/urdf_manipulator.h"

#include <fstream>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "tsm/common/error.h"
#include "tsm/model/rigid_body_dynamics.h"

namespace tsm {
namespace {

KDL::Vector ToKdl(const Vec& v) { return KDL::Vector(v(0), v(1), v(2)); }

KDL::JntArray ToJnt(const Vec& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  for (int i = 0; i < v.size(); ++i) a(i) = v(i);
  return a;
}

// a = v into an array sized once (no allocation per call).
const KDL::JntArray& Fill(KDL::JntArray& a, const Vec& v) {
  for (int i = 0; i < v.size(); ++i) a(i) = v(i);
  return a;
}

Vec FromJnt(const KDL::JntArray& a) {
  Vec v(static_cast<int>(a.rows()));
  for (int i = 0; i < v.size(); ++i) v(i) = a(i);
  return v;
}

// The per-run KDL solvers (they keep mutable internal state), on the run's
// own copy of the chain: a KDL::Joint about an arbitrary axis caches its
// last rotation in mutable members, so a chain shared between threads races.
struct KdlSolvers {
  KdlSolvers(const KDL::Chain& shared, const KDL::Vector& g, int n)
      : chain(shared),
        dyn(chain, g),
        rne(chain, g),
        h(n),
        q(n),
        qdot(n),
        qddot(n),
        out(n),
        wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()) {}
  KDL::Chain chain;  ///< declared first: the solvers keep a reference to it
  KDL::ChainDynParam dyn;
  KDL::ChainIdSolver_RNE rne;
  KDL::JntSpaceInertiaMatrix h;
  KDL::JntArray q, qdot, qddot;  ///< the call's inputs
  KDL::JntArray out;
  KDL::Wrenches wrenches;  ///< no external wrenches
};

// A run's workspace: the own algorithms', and KDL's solvers only for a
// model on UrdfDynamics::kKdl (copying the chain per run costs the others).
struct UrdfData final : ManipulatorData {
  UrdfData(const KDL::Chain* kdl_chain, const KDL::Vector& g, int n)
      : ManipulatorData(n), zero(Vec::Zero(n)), result(Vec::Zero(n)) {
    if (kdl_chain) kdl.emplace(*kdl_chain, g, n);
  }
  std::optional<KdlSolvers> kdl;
  RigidBodyWorkspace<double> ws;
  Vec zero, result;
};

UrdfData& Data(ManipulatorData& data) { return static_cast<UrdfData&>(data); }

void Check(int status, const char* what) {
  if (status < 0) {
    throw InvalidArgument("urdf",
                          std::string(what) + " failed (KDL error " + std::to_string(status) + ")");
  }
}

// One KDL segment per body: a rotation about the body's axis through the
// joint's origin, then the body's pose at q = 0 (kdl_parser's convention).
KDL::Chain KdlChain(const UrdfChain& urdf) {
  KDL::Chain chain;
  for (const UrdfBody& b : urdf.bodies) {
    KDL::Rotation r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = b.rotation(i, j);
    const KDL::Vector p(b.translation(0), b.translation(1), b.translation(2));
    const KDL::Vector axis(b.axis(0), b.axis(1), b.axis(2));
    const KDL::Joint joint(b.joint, p, r * axis, KDL::Joint::RotAxis);
    const Eigen::Matrix3d& i = b.inertia;
    const KDL::RigidBodyInertia inertia(
        b.mass, KDL::Vector(b.com(0), b.com(1), b.com(2)),
        KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
    chain.addSegment(KDL::Segment(b.link, joint, KDL::Frame(r, p), inertia));
  }
  return chain;
}

// The chain as the own algorithms' plain data.
RigidBodyChain RigidBodyChainOf(const UrdfChain& urdf, const Vec& joint_inertia,
                                const Vec& gravity) {
  RigidBodyChain c;
  c.n = static_cast<int>(urdf.bodies.size());
  for (int i = 0; i < c.n; ++i) {
    const UrdfBody& b = urdf.bodies[static_cast<size_t>(i)];
    c.rotation[i] = b.rotation;
    c.translation[i] = b.translation;
    c.axis[i] = b.axis;
    c.mass[i] = b.mass;
    c.com[i] = b.com;
    c.inertia_com[i] = b.inertia;
    c.rotor_inertia[i] = joint_inertia(i);
  }
  c.gravity = Eigen::Vector3d(gravity(0), gravity(1), gravity(2));
  return c;
}

// The joint inertia of the options, or the file's where asked for.
Vec JointInertia(const UrdfOptions& options, const UrdfChain& chain) {
  const int n = static_cast<int>(chain.bodies.size());
  if (options.joint_inertia_from_file) {
    if (options.joint_inertia.size() != 0) {
      throw InvalidArgument("joint_inertia", "give values or take them from the file, not both");
    }
    Vec j = Vec::Zero(n);
    for (int i = 0; i < n; ++i) {
      if (chain.rotor_inertia[static_cast<size_t>(i)]) j(i) = chain.rotor_inertia[i]->value;
    }
    return j;
  }
  const Vec& armature = options.joint_inertia;
  if (armature.size() == 0) return Vec::Zero(n);
  if (armature.size() != n) {
    throw InvalidArgument("joint_inertia", "expected " + std::to_string(n) +
                                               " values (one per joint), got " +
                                               std::to_string(armature.size()));
  }
  for (int i = 0; i < n; ++i) {
    if (!(armature(i) >= 0.0) || !std::isfinite(armature(i))) {
      throw InvalidArgument("joint_inertia", "expected values >= 0 kg·m², found " +
                                                 FormatValue(armature(i)) + " for joint '" +
                                                 chain.joints[static_cast<size_t>(i)].name + "'");
    }
  }
  return armature;
}

}  // namespace

UrdfManipulator::UrdfManipulator(KDL::Chain chain, RigidBodyChain rbc,
                                 std::shared_ptr<const Source> source, Vec link_scale)
    : chain_(std::move(chain)),
      rbc_(rbc),
      source_(std::move(source)),
      gravity_(source_->options.gravity),
      joint_inertia_(source_->options.joint_inertia),
      link_scale_(std::move(link_scale)) {}

std::unique_ptr<UrdfManipulator> UrdfManipulator::FromString(const std::string& xml,
                                                             const std::string& source,
                                                             const UrdfOptions& options) {
  auto src = std::make_shared<Source>();
  src->xml = xml;
  src->name = source;
  src->options = options;
  Vec& g = src->options.gravity;
  if (g.size() == 0) {
    g = Vec::Zero(3);
    g(2) = -9.81;
  }
  if (g.size() != 3) {
    throw InvalidArgument("gravity",
                          "expected 3 values (x, y, z), got " + std::to_string(g.size()));
  }
  src->chain =
      ReadUrdfChain(xml, source, {options.base_link, options.tip_link, options.locked_positions});
  src->options.joint_inertia = JointInertia(options, src->chain);
  src->joint_inertia_from_file = options.joint_inertia_from_file;
  src->options.joint_inertia_from_file = false;  // resolved: the values stand for the file's
  KDL::Chain chain = KdlChain(src->chain);
  const RigidBodyChain rbc =
      RigidBodyChainOf(src->chain, src->options.joint_inertia, src->options.gravity);
  const int n = static_cast<int>(chain.getNrOfJoints());
  return std::unique_ptr<UrdfManipulator>(
      new UrdfManipulator(std::move(chain), rbc, std::move(src), Vec::Ones(n)));
}

std::unique_ptr<UrdfManipulator> UrdfManipulator::FromFile(const std::string& path,
                                                           const UrdfOptions& options) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument("file", "cannot open " + path);
  std::stringstream text;
  text << in.rdbuf();
  return FromString(text.str(), path, options);
}

std::unique_ptr<ManipulatorData> UrdfManipulator::CreateData() const {
  return std::make_unique<UrdfData>(kdl() ? &chain_ : nullptr, ToKdl(gravity_), dof());
}

void UrdfManipulator::MassIntoData(const Vec& q, ManipulatorData& data) const {
  KdlSolvers& k = *Data(data).kdl;
  Check(k.dyn.JntToMass(Fill(k.q, q), k.h), "JntToMass");
  data.m = k.h.data;  // sized once: no allocation
  data.m.diagonal() += joint_inertia_;
}

Mat UrdfManipulator::DoM(const Vec& q, ManipulatorData& data) const {
  if (!kdl()) {
    Crba(rbc_, q, Data(data).ws, data.m);
    return data.m;
  }
  MassIntoData(q, data);
  return data.m;
}

Vec UrdfManipulator::DoG(const Vec& q, ManipulatorData& data) const {
  UrdfData& d = Data(data);
  if (!kdl()) {
    Rnea(rbc_, q, d.zero, d.zero, d.ws, d.result);
    return d.result;
  }
  KdlSolvers& k = *d.kdl;
  Check(k.dyn.JntToGravity(Fill(k.q, q), k.out), "JntToGravity");
  return FromJnt(k.out);
}

Vec UrdfManipulator::DoCoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& data) const {
  UrdfData& d = Data(data);
  if (!kdl()) {
    Rnea(rbc_, q, qdot, d.zero, d.ws, d.result);  // C q̇ + G
    const Vec cg = d.result;
    Rnea(rbc_, q, d.zero, d.zero, d.ws, d.result);
    return cg - d.result;
  }
  KdlSolvers& k = *d.kdl;
  Check(k.dyn.JntToCoriolis(Fill(k.q, q), Fill(k.qdot, qdot), k.out), "JntToCoriolis");
  return FromJnt(k.out);
}

void UrdfManipulator::DoForwardDynamics(const double* q_in, const double* qdot_in, const Vec& tau,
                                        ManipulatorData& data, double* qddot_out) const {
  const int n = static_cast<int>(tau.size());
  const Vec q = ConstVecMap(q_in, n), qdot = ConstVecMap(qdot_in, n);  // as ABA and KDL take
  VecMap qddot(qddot_out, n);
  UrdfData& d = Data(data);
  if (!kdl()) {
    Aba(rbc_, q, qdot, tau, d.ws, d.result);
    qddot = d.result;
    return;
  }
  MassIntoData(q, data);  // also fills the KDL input q
  KdlSolvers& k = *d.kdl;
  data.llt.compute(data.m);
  k.qddot.data.setZero();
  Check(k.rne.CartToJnt(k.q, Fill(k.qdot, qdot), k.qddot, k.wrenches, k.out), "CartToJnt");
  qddot = data.llt.solve(tau - k.out.data);
}

Vec UrdfManipulator::DoInverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                                       ManipulatorData& data) const {
  UrdfData& d = Data(data);
  if (!kdl()) {
    Rnea(rbc_, q, qdot, qddot, d.ws, d.result);
    return d.result;
  }
  KdlSolvers& k = *d.kdl;
  Check(k.rne.CartToJnt(Fill(k.q, q), Fill(k.qdot, qdot), Fill(k.qddot, qddot), k.wrenches, k.out),
        "CartToJnt");
  return FromJnt(k.out) + joint_inertia_.cwiseProduct(qddot);
}

std::optional<double> UrdfManipulator::PotentialEnergy(const Vec& q) const {
  const KDL::Chain chain = chain_;  // own copy: see UrdfData
  KDL::ChainFkSolverPos_recursive fk(chain);
  const KDL::JntArray jq = ToJnt(q);
  const KDL::Vector g = ToKdl(gravity_);
  double v = 0.0;
  for (unsigned s = 0; s < chain_.getNrOfSegments(); ++s) {
    KDL::Frame f;  // the tip frame of segment s, in which its inertia is expressed
    Check(fk.JntToCart(jq, f, static_cast<int>(s) + 1), "JntToCart");
    const KDL::RigidBodyInertia& inertia = chain_.getSegment(s).getInertia();
    v -= inertia.getMass() * KDL::dot(g, f * inertia.getCOG());
  }
  return v;
}

std::unique_ptr<Manipulator> UrdfManipulator::WithScaledLinks(const Vec& factors) const {
  if (factors.size() != dof()) {
    throw InvalidArgument("factors", "expected " + std::to_string(dof()) +
                                         " values (one per link), got " +
                                         std::to_string(factors.size()));
  }
  for (int i = 0; i < dof(); ++i) {
    RequireGreater("factors[" + std::to_string(i) + "]", factors(i), 0.0);
  }
  RigidBodyChain rbc = rbc_;
  for (int i = 0; i < dof(); ++i) {
    rbc.mass[i] *= factors(i);
    rbc.inertia_com[i] *= factors(i);
  }
  KDL::Chain scaled;
  int joint = -1;  // the moving joint whose link a segment belongs to
  for (unsigned s = 0; s < chain_.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain_.getSegment(s);
    if (seg.getJoint().getType() != KDL::Joint::Fixed) ++joint;
    const double factor = joint < 0 ? 1.0 : factors(joint);  // fixed links before joint 1: base
    scaled.addSegment(KDL::Segment(seg.getName(), seg.getJoint(), seg.getFrameToTip(),
                                   factor * seg.getInertia()));
  }
  return std::unique_ptr<Manipulator>(
      new UrdfManipulator(std::move(scaled), rbc, source_, link_scale_.cwiseProduct(factors)));
}

}  // namespace tsm
