#include "tsm/report/model_report.h"

#include "tsm/common/error.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/model/urdf_manipulator.h"

namespace tsm {
namespace {

const UrdfManipulator* AsUrdfModel(const std::shared_ptr<const Manipulator>& m) {
  return dynamic_cast<const UrdfManipulator*>(&RigidPart(*m));
}

nlohmann::json UrdfModelJson(const UrdfManipulator& m) {
  const UrdfChain& c = m.urdf_chain();
  nlohmann::json bodies = nlohmann::json::array();
  for (std::size_t i = 0; i < c.bodies.size(); ++i) {
    const UrdfBody& b = c.bodies[i];
    bodies.push_back({{"joint", b.joint},
                      {"link", b.link},
                      {"lumped", b.lumped},
                      {"mass", b.mass * m.link_scale()(static_cast<int>(i))}});
  }
  nlohmann::json locked = nlohmann::json::array();
  for (const LockedJoint& l : c.locked) {
    locked.push_back({{"joint", l.name}, {"position", l.position}, {"lumped_into", l.body}});
  }
  nlohmann::json inertia = nlohmann::json::array();
  for (std::size_t i = 0; i < c.bodies.size(); ++i) {
    const auto& declared = c.rotor_inertia[i];
    std::string source = "none";
    if (m.joint_inertia_from_file()) {
      source = declared ? declared->where : "not in the file: 0";
    } else if (m.joint_inertia()(static_cast<int>(i)) != 0.0) {
      source = "spec";
    }
    inertia.push_back({{"joint", c.bodies[i].joint},
                       {"value", m.joint_inertia()(static_cast<int>(i))},
                       {"source", source}});
  }
  return {{"file", m.source()},
          {"robot", c.robot},
          {"bodies", bodies},
          {"locked_joints", locked},
          {"unlimited_joints", c.unlimited},
          {"joint_inertia", inertia},
          {"base_links", c.base_links},
          {"warnings", c.warnings}};
}

std::string Names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string UrdfModelText(const std::string& which, const UrdfManipulator& m) {
  const UrdfChain& c = m.urdf_chain();
  const std::string head = which + " model " + m.source() + ": ";
  std::string out;
  for (const UrdfBody& b : c.bodies) {
    if (!b.lumped.empty()) out += head + "lumped into " + b.link + ": " + Names(b.lumped) + "\n";
  }
  for (const LockedJoint& l : c.locked) {
    out += head + "joint " + l.name + " locked at " + FormatValue(l.position) + " (lumped into " +
           l.body + ")\n";
  }
  if (!c.unlimited.empty()) {
    out += head + "no <limit>, taken as unlimited: " + Names(c.unlimited) + "\n";
  }
  if (!c.base_links.empty()) {
    out += head + "fixed to the base, not simulated: " + Names(c.base_links) + "\n";
  }
  if (m.joint_inertia_from_file()) {
    for (std::size_t i = 0; i < c.bodies.size(); ++i) {
      const auto& d = c.rotor_inertia[i];
      out += head + "joint inertia of " + c.bodies[i].joint + ": " +
             (d ? FormatValue(d->value) + " kg·m² from " + d->where : "none in the file, 0") + "\n";
    }
  }
  return out;
}

}  // namespace

nlohmann::json ModelReportJson(const ProblemSpec& spec) {
  nlohmann::json out = nlohmann::json::object();
  if (const UrdfManipulator* p = AsUrdfModel(spec.plant)) out["plant"] = UrdfModelJson(*p);
  if (spec.nominal != spec.plant) {
    if (const UrdfManipulator* n = AsUrdfModel(spec.nominal)) out["nominal"] = UrdfModelJson(*n);
  }
  return out.empty() ? nlohmann::json() : out;
}

std::string ModelReportText(const ProblemSpec& spec) {
  std::string out;
  const UrdfManipulator* p = AsUrdfModel(spec.plant);
  if (p) out += UrdfModelText("plant", *p);
  const UrdfManipulator* n = AsUrdfModel(spec.nominal);
  // The nominal model's lines only where they differ from the plant's.
  if (n && (!p || UrdfModelText("", *n) != UrdfModelText("", *p))) {
    out += UrdfModelText("nominal", *n);
  }
  return out;
}

}  // namespace tsm
