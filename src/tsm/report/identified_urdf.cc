#include "tsm/report/identified_urdf.h"

#include <cctype>
#include <cstdio>

#include "tsm/common/error.h"

namespace tsm {
namespace {

struct Span {
  size_t begin = std::string::npos, end = std::string::npos;  ///< [begin, end)
  bool found() const { return begin != std::string::npos; }
};

// The start tag `<link ... name="NAME" ...>` (either quote) and the element's end.
struct LinkElement {
  Span start_tag, element;
  bool self_closing = false;
};

bool HasName(const std::string& tag, const std::string& name) {
  for (const char quote : {'"', '\''}) {
    const std::string attr = std::string("name=") + quote + name + quote;
    for (size_t at = tag.find(attr); at != std::string::npos; at = tag.find(attr, at + 1)) {
      if (at > 0 && std::isspace(static_cast<unsigned char>(tag[at - 1]))) return true;
    }
  }
  return false;
}

LinkElement FindLink(const std::string& xml, const std::string& name) {
  LinkElement out;
  for (size_t at = xml.find("<link"); at != std::string::npos; at = xml.find("<link", at + 1)) {
    if (!std::isspace(static_cast<unsigned char>(xml[at + 5]))) continue;  // e.g. <linkage
    const size_t close = xml.find('>', at);
    if (close == std::string::npos) break;
    if (!HasName(xml.substr(at, close - at), name)) continue;
    out.start_tag = {at, close + 1};
    out.self_closing = xml[close - 1] == '/';
    if (out.self_closing) {
      out.element = out.start_tag;
    } else {
      const size_t end = xml.find("</link>", close);
      if (end == std::string::npos) break;
      out.element = {at, end + 7};
    }
    return out;
  }
  throw InvalidArgument(name, "link element not found in the URDF text");
}

// The <inertial>…</inertial> inside the link element, if any.
Span FindInertial(const std::string& xml, const LinkElement& link) {
  if (link.self_closing) return {};
  const size_t at = xml.find("<inertial", link.start_tag.end);
  if (at == std::string::npos || at >= link.element.end) return {};
  const size_t end = xml.find("</inertial>", at);
  if (end == std::string::npos || end >= link.element.end) return {};
  return {at, end + 11};
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string InertialXml(const RigidBodyChain& c, int i) {
  const Eigen::Vector3d& com = c.com[i];
  const Eigen::Matrix3d& in = c.inertia_com[i];
  return "<inertial>\n      <origin xyz=\"" + Number(com.x()) + " " + Number(com.y()) + " " +
         Number(com.z()) + "\" rpy=\"0 0 0\"/>\n      <mass value=\"" + Number(c.mass[i]) +
         "\"/>\n      <inertia ixx=\"" + Number(in(0, 0)) + "\" ixy=\"" + Number(in(0, 1)) +
         "\" ixz=\"" + Number(in(0, 2)) + "\" iyy=\"" + Number(in(1, 1)) + "\" iyz=\"" +
         Number(in(1, 2)) + "\" izz=\"" + Number(in(2, 2)) +
         "\"/>\n      <!-- identified by tsm-tune identify -->\n    </inertial>";
}

// Replaces the link's <inertial> with `inertial`; a link without one gets it
// inserted when `insert` is set.
void SetInertial(std::string& xml, const std::string& link_name, const std::string& inertial,
                 bool insert) {
  const LinkElement link = FindLink(xml, link_name);
  const Span span = FindInertial(xml, link);
  if (span.found()) {
    xml.replace(span.begin, span.end - span.begin, inertial);
  } else if (insert) {
    if (link.self_closing) {
      const std::string tag =
          xml.substr(link.start_tag.begin, link.start_tag.end - 2 - link.start_tag.begin);
      xml.replace(link.start_tag.begin, link.start_tag.end - link.start_tag.begin,
                  tag + ">\n    " + inertial + "\n  </link>");
    } else {
      xml.insert(link.start_tag.end, "\n    " + inertial);
    }
  }
}

}  // namespace

std::string IdentifiedUrdf(const std::string& xml, const UrdfChain& chain,
                           const RigidBodyChain& identified) {
  std::string out = xml;
  for (size_t i = 0; i < chain.bodies.size(); ++i) {
    const UrdfBody& body = chain.bodies[i];
    SetInertial(out, body.link, InertialXml(identified, static_cast<int>(i)), true);
    for (const std::string& lumped : body.lumped) {
      SetInertial(out, lumped, "<!-- inertial identified into link " + body.link + " -->", false);
    }
  }
  return out;
}

}  // namespace tsm
