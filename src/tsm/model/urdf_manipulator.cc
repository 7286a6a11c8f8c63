#include "tsm/model/urdf_manipulator.h"

#include <fstream>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <sstream>
#include <utility>

#include "tsm/common/error.h"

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

// The per-run KDL solvers (they keep mutable internal state).
struct UrdfData final : ManipulatorData {
  UrdfData(const KDL::Chain& chain, const KDL::Vector& g, int n)
      : ManipulatorData(n),
        dyn(chain, g),
        rne(chain, g),
        h(n),
        q(n),
        qdot(n),
        qddot(n),
        out(n),
        wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()) {}
  KDL::ChainDynParam dyn;
  KDL::ChainIdSolver_RNE rne;
  KDL::JntSpaceInertiaMatrix h;
  KDL::JntArray q, qdot, qddot;  ///< the call's inputs
  KDL::JntArray out;
  KDL::Wrenches wrenches;  ///< no external wrenches
};

UrdfData& Data(ManipulatorData& data) { return static_cast<UrdfData&>(data); }

void Check(int status, const char* what) {
  if (status < 0) {
    throw InvalidArgument("urdf",
                          std::string(what) + " failed (KDL error " + std::to_string(status) + ")");
  }
}

}  // namespace

UrdfManipulator::UrdfManipulator(KDL::Chain chain, Vec gravity)
    : chain_(std::move(chain)), gravity_(std::move(gravity)) {}

std::unique_ptr<UrdfManipulator> UrdfManipulator::FromString(const std::string& xml,
                                                             const std::string& source,
                                                             const UrdfOptions& options) {
  Vec g = options.gravity;
  if (g.size() == 0) {
    g = Vec::Zero(3);
    g(2) = -9.81;
  }
  if (g.size() != 3) {
    throw InvalidArgument("gravity",
                          "expected 3 values (x, y, z), got " + std::to_string(g.size()));
  }
  KDL::Tree tree;
  if (!kdl_parser::treeFromString(xml, tree)) {
    throw InvalidArgument("file", source + ": not a URDF that kdl_parser can read");
  }
  KDL::Chain chain;
  if (!tree.getChain(options.base_link, options.tip_link, chain)) {
    throw InvalidArgument("base_link/tip_link", source + ": no chain from link '" +
                                                    options.base_link + "' to link '" +
                                                    options.tip_link + "'");
  }
  const int n = static_cast<int>(chain.getNrOfJoints());
  if (n < 1 || n > kMaxDof) {
    throw InvalidArgument("tip_link", source + ": the chain has " + std::to_string(n) +
                                          " moving joints; 1 to " + std::to_string(kMaxDof) +
                                          " are supported");
  }
  return std::unique_ptr<UrdfManipulator>(new UrdfManipulator(std::move(chain), g));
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
  return std::make_unique<UrdfData>(chain_, ToKdl(gravity_), dof());
}

Mat UrdfManipulator::DoM(const Vec& q, ManipulatorData& data) const {
  UrdfData& d = Data(data);
  Check(d.dyn.JntToMass(Fill(d.q, q), d.h), "JntToMass");
  Mat m(dof(), dof());
  for (int i = 0; i < dof(); ++i)
    for (int j = 0; j < dof(); ++j) m(i, j) = d.h(i, j);
  return m;
}

Vec UrdfManipulator::DoG(const Vec& q, ManipulatorData& data) const {
  UrdfData& d = Data(data);
  Check(d.dyn.JntToGravity(Fill(d.q, q), d.out), "JntToGravity");
  return FromJnt(d.out);
}

Vec UrdfManipulator::DoCoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& data) const {
  UrdfData& d = Data(data);
  Check(d.dyn.JntToCoriolis(Fill(d.q, q), Fill(d.qdot, qdot), d.out), "JntToCoriolis");
  return FromJnt(d.out);
}

Vec UrdfManipulator::DoInverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                                       ManipulatorData& data) const {
  UrdfData& d = Data(data);
  Check(d.rne.CartToJnt(Fill(d.q, q), Fill(d.qdot, qdot), Fill(d.qddot, qddot), d.wrenches, d.out),
        "CartToJnt");
  return FromJnt(d.out);
}

std::optional<double> UrdfManipulator::PotentialEnergy(const Vec& q) const {
  KDL::ChainFkSolverPos_recursive fk(chain_);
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
  KDL::Chain scaled;
  int joint = -1;  // the moving joint whose link a segment belongs to
  for (unsigned s = 0; s < chain_.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain_.getSegment(s);
    if (seg.getJoint().getType() != KDL::Joint::Fixed) ++joint;
    const double factor = joint < 0 ? 1.0 : factors(joint);  // fixed links before joint 1: base
    scaled.addSegment(KDL::Segment(seg.getName(), seg.getJoint(), seg.getFrameToTip(),
                                   factor * seg.getInertia()));
  }
  return std::unique_ptr<Manipulator>(new UrdfManipulator(std::move(scaled), gravity_));
}

}  // namespace tsm
