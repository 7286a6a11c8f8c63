#include "tsm/model/urdf_document.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstring>

#include "tsm/common/error.h"

namespace tsm {
namespace {

using tinyxml2::XMLElement;

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw InvalidArgument("file", source + ": " + what);
}

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A xacro element anywhere below `e` (xacro:property, xacro:macro, ...).
bool HasXacroElement(const XMLElement& e) {
  for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::strncmp(c->Name(), "xacro:", 6) == 0 || HasXacroElement(*c)) return true;
  }
  return false;
}

void RefuseXacro(const XMLElement& robot, const std::string& source) {
  // Not by the xmlns:xacro declaration: xacro's own output keeps it.
  if (EndsWith(source, ".xacro") || HasXacroElement(robot)) {
    Fail(source,
         "is a xacro file (macros, not a URDF): expand it first, e.g. `xacro " + source +
             " > robot.urdf` in a ROS installation (Debian 12 packages no xacro), and give the "
             "expanded file");
  }
}

// The attribute `name` of `e` as a finite number, checked by `ok`.
double Number(const XMLElement& e, const char* name, const std::string& where,
              const std::string& source, bool (*ok)(double), const char* expected) {
  double v = NAN;
  if (e.QueryDoubleAttribute(name, &v) != tinyxml2::XML_SUCCESS || !std::isfinite(v) || !ok(v)) {
    const char* text = e.Attribute(name);
    Fail(source, where + ": " + name + " = \"" + (text ? text : "") + "\", expected " + expected);
  }
  return v;
}

bool NonNegative(double v) { return v >= 0.0; }
bool Positive(double v) { return v > 0.0; }

// Drake's reflected inertia: <transmission> with <joint name> and an
// <actuator> holding <drake:rotor_inertia value> and <drake:gear_ratio
// value> (default 1); reflected inertia = gear_ratio² · rotor_inertia.
void ReadTransmissions(const XMLElement& robot, const std::string& source, UrdfDocument& doc) {
  for (const XMLElement* t = robot.FirstChildElement("transmission"); t;
       t = t->NextSiblingElement("transmission")) {
    const char* tname = t->Attribute("name");
    const std::string where = "<transmission name='" + std::string(tname ? tname : "") + "'>";
    const XMLElement* joint = t->FirstChildElement("joint");
    const XMLElement* actuator = t->FirstChildElement("actuator");
    if (!joint || !joint->Attribute("name") || !actuator) continue;  // not ours to judge
    const XMLElement* rotor = actuator->FirstChildElement("drake:rotor_inertia");
    if (!rotor) continue;
    const double j = Number(*rotor, "value", where + " <drake:rotor_inertia>", source, NonNegative,
                            "a number >= 0 [kg·m²]");
    double r = 1.0;
    if (const XMLElement* gear = actuator->FirstChildElement("drake:gear_ratio")) {
      r = Number(*gear, "value", where + " <drake:gear_ratio>", source, Positive, "a number > 0");
    }
    doc.rotor_inertia[joint->Attribute("name")] = {
        r * r * j, where + ": drake:gear_ratio² · drake:rotor_inertia (" + FormatValue(r) + "² · " +
                       FormatValue(j) + " kg·m²)"};
  }
}

// Per joint: a missing <limit> on a revolute joint, and <dynamics armature>.
void ReadJoints(XMLElement& robot, const std::string& source, UrdfDocument& doc) {
  for (XMLElement* j = robot.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    if (!name) continue;  // urdfdom names the problem
    const std::string where = "joint '" + std::string(name) + "'";
    if (const XMLElement* dyn = j->FirstChildElement("dynamics");
        dyn && dyn->Attribute("armature")) {
      const double a = Number(*dyn, "armature", where + " <dynamics>", source, NonNegative,
                              "a number >= 0 [kg·m²]");
      if (!doc.rotor_inertia.count(name)) {
        doc.rotor_inertia[name] = {a, where + " <dynamics armature>"};
      }
    }
    const char* type = j->Attribute("type");
    if (type && std::strcmp(type, "revolute") == 0 && !j->FirstChildElement("limit")) {
      // urdfdom requires effort and velocity; 0 is "not declared" for both.
      XMLElement* limit = j->InsertNewChildElement("limit");
      limit->SetAttribute("effort", 0);
      limit->SetAttribute("velocity", 0);
      doc.unlimited_joints.push_back(name);
    }
  }
}

}  // namespace

UrdfDocument ReadUrdfDocument(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument parsed;
  if (parsed.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    Fail(source, "not a valid URDF (malformed XML at line " +
                     std::to_string(parsed.ErrorLineNum()) + ": " + parsed.ErrorName() + ")");
  }
  XMLElement* robot = parsed.RootElement();
  if (!robot || std::strcmp(robot->Name(), "robot") != 0) {
    Fail(source, std::string("not a valid URDF (the root element is <") +
                     (robot ? robot->Name() : "") + ">, expected <robot>)");
  }
  RefuseXacro(*robot, source);
  UrdfDocument doc;
  ReadTransmissions(*robot, source, doc);
  ReadJoints(*robot, source, doc);
  if (doc.unlimited_joints.empty()) {
    doc.text = xml;  // unchanged: urdfdom sees the user's text
  } else {
    tinyxml2::XMLPrinter printer;
    parsed.Print(&printer);
    doc.text = printer.CStr();
  }
  return doc;
}

}  // namespace tsm
