#include "tsm/model/urdf_chain.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <mutex>
#include <set>

#include "tsm/common/error.h"

namespace tsm {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

[[noreturn]] void Fail(const std::string& field, const std::string& source,
                       const std::string& what) {
  throw InvalidArgument(field, source + ": " + what);
}

// Collects what urdfdom reports through console_bridge (instead of printing
// it), so that a parse failure is one error message that quotes the reasons.
class CapturedLog final : public console_bridge::OutputHandler {
 public:
  CapturedLog() : lock_(Mutex()) {
    previous_ = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(this);
  }
  ~CapturedLog() override { console_bridge::useOutputHandler(previous_); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  // Every error, in order: urdfdom says what is wrong first and where (the
  // joint or link) in the lines after it.
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    error_ += (error_.empty() ? "" : "; ") + text;
  }
  const std::string& errors() const { return error_; }

 private:
  static std::mutex& Mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  console_bridge::OutputHandler* previous_ = nullptr;
  std::string error_;
};

Isometry3d ToIsometry(const urdf::Pose& p) {
  Isometry3d t = Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

Vector3d Axis(const urdf::Joint& j) { return Vector3d(j.axis.x, j.axis.y, j.axis.z); }

bool Moving(const urdf::Joint& j) { return j.type != urdf::Joint::FIXED; }

std::string TypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    default:
      return "of an unknown type";
  }
}

// Mass, first moment and rotational inertia about the body origin of the
// links lumped into one body, all in the body frame.
struct Accumulator {
  double mass = 0.0;
  Vector3d moment = Vector3d::Zero();
  Matrix3d inertia = Matrix3d::Zero();

  // A link's inertial, with the link frame at `pose` in the body frame.
  void Add(const urdf::Inertial& in, const Isometry3d& pose) {
    const Isometry3d frame = pose * ToIsometry(in.origin);  // the inertial frame
    Matrix3d ic;
    ic << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Matrix3d r = frame.linear();
    const Vector3d c = frame.translation();
    mass += in.mass;
    moment += in.mass * c;
    // Parallel axes: about the origin = about the COM + m (|c|² 1 − c cᵀ).
    inertia += r * ic * r.transpose() +
               in.mass * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose());
  }

  void Into(UrdfBody& body) const {
    body.mass = mass;
    body.com = mass > 0.0 ? Vector3d(moment / mass) : Vector3d::Zero();
    const Vector3d& c = body.com;
    body.inertia = inertia - mass * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose());
    body.inertia = 0.5 * (body.inertia + body.inertia.transpose());
  }
};

// A link's declared inertia: mass >= 0 and the rotational inertia (about
// the centre of mass) positive semidefinite to rounding; what no rigid body
// has but the dynamics can take (zero mass with inertia, principal inertias
// failing A + B >= C) goes into `warnings`.
void CheckInertial(const urdf::Link& link, const std::string& source,
                   std::vector<std::string>& warnings) {
  if (!link.inertial) return;
  const urdf::Inertial& in = *link.inertial;
  const std::string where = "link '" + link.name + "' <inertial>";
  if (!std::isfinite(in.mass) || !(in.mass >= 0.0)) {
    Fail("file", source, where + ": mass " + FormatValue(in.mass) + ", expected a number >= 0 kg");
  }
  Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!i.allFinite()) Fail("file", source, where + ": the inertia has a non-finite entry");
  const Vector3d eig = Eigen::SelfAdjointEigenSolver<Matrix3d>(i).eigenvalues();
  const double tolerance = 1e-12 * std::max(1.0, eig(2));
  if (eig(0) < -tolerance) {
    Fail("file", source,
         where + ": the inertia is not positive semidefinite (smallest eigenvalue " +
             FormatValue(eig(0)) + " kg·m²)");
  }
  if (in.mass == 0.0 && eig(2) > 0.0) {
    warnings.push_back(where + " has mass 0 and a non-zero inertia (largest principal value " +
                       FormatValue(eig(2)) +
                       " kg·m²), which no rigid body has; taken as given: a rotational inertia "
                       "without mass");
  } else if (eig(0) + eig(1) < eig(2) - tolerance) {
    warnings.push_back(where + ": its principal inertias " + FormatValue(eig(0)) + ", " +
                       FormatValue(eig(1)) + ", " + FormatValue(eig(2)) +
                       " kg·m² fail the triangle inequality A + B >= C that every rigid body "
                       "meets; taken as given");
  }
}

// The rigid motion of a locked joint at `position`.
Isometry3d LockedMotion(const urdf::Joint& j, double position) {
  Isometry3d t = Isometry3d::Identity();
  const Vector3d axis = Axis(j).normalized();
  if (j.type == urdf::Joint::PRISMATIC) {
    t.translation() = position * axis;
  } else if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
    t.linear() = Eigen::AngleAxisd(position, axis).toRotationMatrix();
  }
  return t;
}

class ChainBuilder {
 public:
  ChainBuilder(const urdf::ModelInterface& model, const UrdfDocument& doc,
               const std::string& source, const UrdfChainOptions& options)
      : model_(model), doc_(doc), source_(source), options_(options) {}

  UrdfChain Build() {
    chain_.robot = model_.getName();
    const std::vector<urdf::LinkConstSharedPtr> path = Path();
    for (const auto& [name, position] : options_.locked_positions) {
      if (!std::isfinite(position)) {
        Fail("locked_joints", source_, "joint '" + name + "': expected a finite position");
      }
    }
    for (const urdf::LinkConstSharedPtr& link : path) on_path_.insert(link->name);
    Isometry3d pose = Isometry3d::Identity();  // current link in the current body's frame
    Accumulator acc;
    BaseLink(*path.front());
    for (std::size_t k = 1; k < path.size(); ++k) {
      const urdf::Link& link = *path[k];
      const urdf::Joint& joint = *link.parent_joint;
      CheckPathJoint(joint);
      if (Moving(joint)) {
        if (!chain_.bodies.empty()) acc.Into(chain_.bodies.back());
        chain_.bodies.push_back(
            NewBody(joint, link, pose * ToIsometry(joint.parent_to_joint_origin_transform)));
        acc = Accumulator();
        pose = Isometry3d::Identity();
      } else {
        pose = pose * ToIsometry(joint.parent_to_joint_origin_transform);
        if (!chain_.bodies.empty()) chain_.bodies.back().lumped.push_back(link.name);
      }
      if (chain_.bodies.empty()) {
        BaseLink(link);
        continue;
      }
      Lump(link, pose, acc, /*on_path=*/true);
    }
    if (chain_.bodies.empty() || static_cast<int>(chain_.bodies.size()) > kMaxDof) {
      Fail("tip_link", source_,
           "the chain from link '" + options_.base_link + "' to link '" + options_.tip_link +
               "' has " + std::to_string(chain_.bodies.size()) + " moving joints; 1 to " +
               std::to_string(kMaxDof) + " are supported");
    }
    acc.Into(chain_.bodies.back());
    chain_.tip_rotation = pose.linear();
    chain_.tip_translation = pose.translation();
    CheckLockedNames();
    return std::move(chain_);
  }

 private:
  // The links from the base link to the tip link.
  std::vector<urdf::LinkConstSharedPtr> Path() const {
    for (const std::string* name : {&options_.base_link, &options_.tip_link}) {
      if (!model_.getLink(*name)) {
        Fail(name == &options_.base_link ? "base_link" : "tip_link", source_,
             "no link named '" + *name + "' in robot '" + model_.getName() + "'");
      }
    }
    std::vector<urdf::LinkConstSharedPtr> path;
    for (urdf::LinkConstSharedPtr l = model_.getLink(options_.tip_link); l; l = l->getParent()) {
      path.insert(path.begin(), l);
      if (l->name == options_.base_link) return path;
    }
    Fail("base_link", source_,
         "link '" + options_.base_link + "' is not on the path from the root to link '" +
             options_.tip_link + "'");
  }

  void CheckPathJoint(const urdf::Joint& j) const {
    if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS &&
        j.type != urdf::Joint::FIXED) {
      Fail("file", source_,
           "joint '" + j.name + "' on the chain is " + TypeName(j.type) +
               "; only revolute, continuous and fixed joints are supported on the chain");
    }
    if (j.mimic) {
      Fail("file", source_,
           "joint '" + j.name + "' on the chain mimics joint '" + j.mimic->joint_name +
               "'; mimic joints on the chain are not supported (a coupled joint is no "
               "independent degree of freedom): make it an independent joint, or end the chain "
               "before it");
    }
  }

  UrdfBody NewBody(const urdf::Joint& joint, const urdf::Link& link, const Isometry3d& origin) {
    UrdfBody body;
    body.joint = joint.name;
    body.link = link.name;
    body.rotation = origin.linear();
    body.translation = origin.translation();
    const Vector3d axis = Axis(joint);
    if (!(axis.norm() > 0.0) || !axis.allFinite()) {
      Fail("file", source_, "joint '" + joint.name + "': the axis is zero");
    }
    body.axis = axis.normalized();
    JointInfo info;
    info.name = joint.name;
    const bool unlimited = std::find(doc_.unlimited_joints.begin(), doc_.unlimited_joints.end(),
                                     joint.name) != doc_.unlimited_joints.end();
    if (joint.limits) {
      if (joint.type == urdf::Joint::REVOLUTE && !unlimited) {
        info.lower = joint.limits->lower;
        info.upper = joint.limits->upper;
      }
      info.effort = joint.limits->effort;
    }
    if (unlimited) chain_.unlimited.push_back(joint.name);
    chain_.joints.push_back(info);
    const auto rotor = doc_.rotor_inertia.find(joint.name);
    chain_.rotor_inertia.push_back(rotor == doc_.rotor_inertia.end()
                                       ? std::nullopt
                                       : std::optional<DeclaredRotorInertia>(rotor->second));
    return body;
  }

  // A link fixed to the base: not simulated.
  void BaseLink(const urdf::Link& link) {
    if (link.inertial && link.inertial->mass > 0.0) chain_.base_links.push_back(link.name);
  }

  // Adds `link` (at `pose` in the body frame) and every link below it off
  // the path to the current body.
  void Lump(const urdf::Link& link, const Isometry3d& pose, Accumulator& acc, bool on_path) {
    CheckInertial(link, source_, chain_.warnings);
    if (link.inertial) acc.Add(*link.inertial, pose);
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      if (on_path && on_path_.count(j->child_link_name)) continue;  // the path goes on
      const urdf::LinkConstSharedPtr child = model_.getLink(j->child_link_name);
      if (!child) continue;
      double position = 0.0;
      if (Moving(*j)) {
        const auto given = options_.locked_positions.find(j->name);
        if (given != options_.locked_positions.end()) position = given->second;
        if (position != 0.0 &&
            (j->type == urdf::Joint::FLOATING || j->type == urdf::Joint::PLANAR)) {
          Fail("locked_joints", source_,
               "joint '" + j->name + "' is " + TypeName(j->type) + ": it locks at 0 only");
        }
        chain_.locked.push_back({j->name, position, chain_.bodies.back().link});
      }
      chain_.bodies.back().lumped.push_back(child->name);
      Lump(*child,
           pose * ToIsometry(j->parent_to_joint_origin_transform) * LockedMotion(*j, position), acc,
           /*on_path=*/false);
    }
  }

  // Every locked position the options give names a joint that was locked.
  void CheckLockedNames() const {
    for (const auto& entry : options_.locked_positions) {
      const std::string& name = entry.first;  // a named variable: lambdas cannot capture bindings
      const bool locked = std::any_of(chain_.locked.begin(), chain_.locked.end(),
                                      [&](const LockedJoint& l) { return l.name == name; });
      if (locked) continue;
      const bool on_chain = std::any_of(chain_.joints.begin(), chain_.joints.end(),
                                        [&](const JointInfo& j) { return j.name == name; });
      Fail("locked_joints", source_,
           "joint '" + name + "' " +
               (on_chain ? std::string("is a joint of the chain, which is not locked")
                : model_.getJoint(name) ? std::string("is not a moving joint hanging off the chain")
                                        : "is not in robot '" + model_.getName() + "'"));
    }
  }

  const urdf::ModelInterface& model_;
  const UrdfDocument& doc_;
  const std::string& source_;
  const UrdfChainOptions& options_;
  std::set<std::string> on_path_;
  UrdfChain chain_;
};

}  // namespace

UrdfChain ReadUrdfChain(const std::string& xml, const std::string& source,
                        const UrdfChainOptions& options) {
  const UrdfDocument doc = ReadUrdfDocument(xml, source);
  urdf::ModelInterfaceSharedPtr model;
  {
    CapturedLog log;
    model = urdf::parseURDF(doc.text);
    if (!model) {
      Fail("file", source,
           "not a valid URDF" + (log.errors().empty() ? "" : " (" + log.errors() + ")"));
    }
  }
  return ChainBuilder(*model, doc, source, options).Build();
}

}  // namespace tsm
