#pragma once
// Random serial arms as URDF text, for the property tests of the URDF path:
// 3-7 moving joints (revolute or continuous) about random axes not along z,
// random joint origins (offsets and rotations), links whose inertial frames
// are rotated and offset (so their inertias have products of inertia),
// fixed joints with massive links between the moving ones, and side
// branches through fixed and revolute joints. Base link "base", tip link
// "tip"; the revolute side joints are named side_<k>.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tsm/common/random.h"

namespace tsm::test {

struct RandomUrdf {
  std::string xml;
  int dof = 0;
  std::vector<std::string> side_joints;  ///< revolute joints off the chain
};

namespace random_urdf_detail {

inline std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

inline std::string Triple(Rng& rng, double lo, double hi) {
  return Num(rng.Uniform(lo, hi)) + " " + Num(rng.Uniform(lo, hi)) + " " + Num(rng.Uniform(lo, hi));
}

// A unit axis at least 25° away from z.
inline std::string Axis(Rng& rng) {
  for (;;) {
    const double x = rng.Normal(), y = rng.Normal(), z = rng.Normal();
    const double n = std::sqrt(x * x + y * y + z * z);
    if (n > 1e-3 && std::fabs(z / n) < 0.9) return Num(x / n) + " " + Num(y / n) + " " + Num(z / n);
  }
}

// A link with a random inertial: principal moments meeting the triangle
// inequality, turned by a random rpy and offset from the link frame.
inline std::string Link(Rng& rng, const std::string& name) {
  const double a = rng.Uniform(0.01, 0.2), b = rng.Uniform(0.01, 0.2);
  const double c = rng.Uniform(std::fabs(a - b) + 0.005, a + b);
  return "  <link name=\"" + name + "\"><inertial><origin xyz=\"" + Triple(rng, -0.2, 0.2) +
         "\" rpy=\"" + Triple(rng, -3.0, 3.0) + "\"/><mass value=\"" + Num(rng.Uniform(0.5, 5.0)) +
         "\"/><inertia ixx=\"" + Num(a) + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + Num(b) +
         "\" iyz=\"0\" izz=\"" + Num(c) + "\"/></inertial></link>\n";
}

inline std::string Joint(Rng& rng, const std::string& name, const std::string& type,
                         const std::string& parent, const std::string& child) {
  std::string j = "  <joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
                  "\"/><child link=\"" + child + "\"/><origin xyz=\"" + Triple(rng, -0.3, 0.3) +
                  "\" rpy=\"" + Triple(rng, -3.0, 3.0) + "\"/>";
  if (type != "fixed") j += "<axis xyz=\"" + Axis(rng) + "\"/>";
  if (type == "revolute") j += "<limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"5\"/>";
  return j + "</joint>\n";
}

}  // namespace random_urdf_detail

/// A random arm of `dof` moving joints (3 to 7).
inline RandomUrdf MakeRandomUrdf(Rng& rng, int dof) {
  using namespace random_urdf_detail;
  RandomUrdf out;
  out.dof = dof;
  std::string body = "  <link name=\"base\"/>\n";
  std::string parent = "base";
  for (int i = 1; i <= dof; ++i) {
    const std::string link = "link" + std::to_string(i);
    body += Link(rng, link);
    body += Joint(rng, "joint" + std::to_string(i), rng.Uniform() < 0.3 ? "continuous" : "revolute",
                  parent, link);
    parent = link;
    if (rng.Uniform() < 0.5) {  // a fixed link on the path
      const std::string fixed = "fixed" + std::to_string(i);
      body +=
          Link(rng, fixed) + Joint(rng, "fixed_joint" + std::to_string(i), "fixed", link, fixed);
      parent = fixed;
    }
    if (rng.Uniform() < 0.5) {  // a side branch, through a fixed or a revolute joint
      const std::string side = "side" + std::to_string(i);
      const bool moving = rng.Uniform() < 0.5;
      const std::string joint = moving ? "side_" + std::to_string(i) : "mount_" + std::to_string(i);
      body += Link(rng, side) + Joint(rng, joint, moving ? "revolute" : "fixed", link, side);
      if (moving) out.side_joints.push_back(joint);
    }
  }
  body += Link(rng, "tip") + Joint(rng, "tool", "fixed", parent, "tip");
  out.xml = "<?xml version=\"1.0\"?>\n<robot name=\"random\">\n" + body + "</robot>\n";
  return out;
}

}  // namespace tsm::test
