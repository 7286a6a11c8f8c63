#include "tsm/common/error.h"
#include "tsm/json/json_vec.h"
#include "tsm/reference/quintic_reference.h"
#include "tsm/reference/setpoint_reference.h"
#include "tsm/reference/sinusoid_reference.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

constexpr size_t kMaxReferenceTerms = 64;

SinusoidTerm ParseTerm(const JsonNode& node, int n, nlohmann::json& echo) {
  SinusoidTerm term{node.At("amplitude").PerJoint(n), node.At("omega").PerJoint(n),
                    node.PerJointOr("phase", n, 0.0)};
  echo["amplitude"] = ToJson(term.amplitude);
  echo["omega"] = ToJson(term.omega);
  echo["phase"] = ToJson(term.phase);
  return term;
}

}  // namespace

std::shared_ptr<const Reference> ParseReference(const JsonNode& node, int n, nlohmann::json& echo) {
  const std::string type = node.At("type").Choice({"sinusoid", "sinusoids", "setpoint", "quintic"});
  echo = nlohmann::json{{"type", type}};
  if (type == "sinusoid") {
    node.RequireKeys({"type", "amplitude", "omega", "phase", "offset"});
    const Vec offset = node.PerJointOr("offset", n, 0.0);
    echo["offset"] = ToJson(offset);
    std::vector<SinusoidTerm> terms = {ParseTerm(node, n, echo)};
    return AtNode(node, [&] { return std::make_shared<const SinusoidReference>(offset, terms); });
  }
  if (type == "sinusoids") {
    node.RequireKeys({"type", "offset", "terms"});
    const Vec offset = node.PerJointOr("offset", n, 0.0);
    echo["offset"] = ToJson(offset);
    const JsonNode list = node.At("terms");
    echo["terms"] = nlohmann::json::array();
    std::vector<SinusoidTerm> terms;
    // Bounded: the spec's checks evaluate q_d on a grid of the horizon.
    if (list.ArraySize() > kMaxReferenceTerms) {
      list.Expected("at most " + std::to_string(kMaxReferenceTerms) + " terms");
    }
    for (size_t k = 0; k < list.ArraySize(); ++k) {
      const JsonNode t = list.Element(k);
      t.RequireKeys({"amplitude", "omega", "phase"});
      nlohmann::json e;
      terms.push_back(ParseTerm(t, n, e));
      echo["terms"].push_back(e);
    }
    return AtNode(node, [&] { return std::make_shared<const SinusoidReference>(offset, terms); });
  }
  if (type == "setpoint") {
    node.RequireKeys({"type", "q"});
    const Vec q = node.At("q").PerJoint(n);
    echo["q"] = ToJson(q);
    return std::make_shared<const SetpointReference>(q);
  }
  node.RequireKeys({"type", "q_start", "q_end", "t_start", "duration"});
  const Vec q_start = node.At("q_start").PerJoint(n);
  const Vec q_end = node.At("q_end").PerJoint(n);
  const double t_start = node.NumberOr("t_start", 0.0);
  const double duration = node.At("duration").Number();
  echo["q_start"] = ToJson(q_start);
  echo["q_end"] = ToJson(q_end);
  echo["t_start"] = t_start;
  echo["duration"] = duration;
  return AtNode(node, [&] {
    return std::make_shared<const QuinticReference>(q_start, q_end, t_start, duration);
  });
}

}  // namespace tsm
