#include "tsm/spec/excitation_spec.h"

#include <algorithm>
#include <cmath>

#include "tsm/common/error.h"
#include "tsm/json/json_node.h"
#include "tsm/json/json_vec.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

// Rows of excitation.csv at most (period × rate_hz).
constexpr double kMaxExcitationRows = 1e7;

// A per-joint limit, every value > 0 and finite; complaints name the element.
Vec PositiveLimit(const JsonNode& node, int n, const std::string& unit) {
  const Vec v = node.PerJoint(n);
  for (int j = 0; j < n; ++j) {
    if (v(j) > 0.0) continue;
    const std::string what = "expected a limit > 0 " + unit + ", found " + FormatValue(v(j));
    if (node.value().is_array()) node.Element(static_cast<size_t>(j)).Fail(what);
    node.Fail(what);
  }
  return v;
}

void ParseExcitationEstimate(const std::optional<JsonNode>& node, ExcitationOptions& o,
                             nlohmann::json& echo) {
  std::string friction = "viscous_coulomb";
  if (node) {
    node->RequireKeys({"rotor_inertia", "friction"});
    if (const auto r = node->Find("rotor_inertia")) o.rotor_inertia = r->Bool();
    if (const auto f = node->Find("friction")) {
      friction = f->Choice({"none", "viscous_coulomb", "viscous_coulomb_offset"});
    }
  }
  o.friction = friction == "none"              ? FrictionColumns::kNone
               : friction == "viscous_coulomb" ? FrictionColumns::kViscousCoulomb
                                               : FrictionColumns::kViscousCoulombOffset;
  echo = {{"rotor_inertia", o.rotor_inertia}, {"friction", friction}};
}

}  // namespace

ExcitationSpec LoadExcitationSpec(const std::string& path) {
  return ParseExcitationSpec(ReadJsonFile(path), path);
}

ExcitationSpec ParseExcitationSpec(const nlohmann::json& json, const std::string& file) {
  const JsonNode root(json, file);
  root.RequireKeys({"name", "description", "model", "period", "harmonics", "rate_hz",
                    "design_points", "velocity_limit", "acceleration_limit", "position_margin",
                    "q0", "estimate", "evaluations", "seed"});
  ExcitationSpec spec;
  spec.file = file;
  nlohmann::json& echo = spec.resolved;
  spec.name = root.At("name").String();
  echo["name"] = spec.name;
  if (const auto d = root.Find("description")) echo["description"] = d->String();

  const UrdfModelSection urdf =
      ParseUrdfModelSection(root.At("model"), "an excitation", echo["model"], spec.warnings);
  spec.model = urdf.model;
  spec.urdf = urdf.urdf;
  const int n = spec.model->dof();

  ExcitationOptions& o = spec.options;
  if (const auto p = root.Find("period")) {
    o.period = p->Number();
    if (!(o.period > 0.0 && o.period <= 1e4)) p->Expected("a period in (0, 10000] s");
  }
  // At most 64: reference.json is a problem spec's "sinusoids" reference, one term a harmonic.
  if (const auto h = root.Find("harmonics")) o.harmonics = static_cast<int>(h->Integer(1, 64));
  o.design_points = std::max(o.design_points, 8 * o.harmonics);
  if (const auto d = root.Find("design_points")) {
    o.design_points = static_cast<int>(d->Integer(4 * o.harmonics, 100000));
  }
  if (const auto r = root.Find("rate_hz")) {
    spec.rate_hz = r->Number();
    if (!(spec.rate_hz > 0.0)) r->Expected("a sample rate > 0 Hz");
    if (spec.rate_hz * o.period > kMaxExcitationRows) {
      r->Fail("one period of " + FormatValue(o.period) + " s at " + FormatValue(spec.rate_hz) +
              " Hz is more than 10^7 rows");
    }
  }
  echo["period"] = o.period;
  echo["harmonics"] = o.harmonics;
  echo["design_points"] = o.design_points;
  echo["rate_hz"] = spec.rate_hz;

  ExcitationLimits& limits = spec.limits;
  limits.velocity = PositiveLimit(root.At("velocity_limit"), n, "rad/s");
  limits.acceleration = PositiveLimit(root.At("acceleration_limit"), n, "rad/s²");
  echo["velocity_limit"] = ToJson(limits.velocity);
  echo["acceleration_limit"] = ToJson(limits.acceleration);
  limits.lower = Vec(n);
  limits.upper = Vec(n);
  const std::vector<JointInfo> joints = spec.model->joints();
  for (int j = 0; j < n; ++j) {
    limits.lower(j) = joints[static_cast<size_t>(j)].lower;
    limits.upper(j) = joints[static_cast<size_t>(j)].upper;
  }
  if (const auto m = root.Find("position_margin")) {
    limits.position_margin = m->Number();
    if (!(limits.position_margin >= 0.0)) m->Expected("a margin >= 0 rad");
    for (int j = 0; j < n; ++j) {
      if (!std::isfinite(limits.lower(j))) continue;
      if (limits.upper(j) - limits.lower(j) > 2.0 * limits.position_margin) continue;
      m->Fail("joint '" + joints[static_cast<size_t>(j)].name + "' (joint " +
              std::to_string(j + 1) + ") has the range [" + FormatValue(limits.lower(j)) + ", " +
              FormatValue(limits.upper(j)) + "] rad: nothing is left inside a margin of " +
              FormatValue(limits.position_margin) + " rad");
    }
  }
  echo["position_margin"] = limits.position_margin;

  // q0: the midpoint of each joint's range (0 for an unlimited joint), a
  // vector, or "optimise" (empty: chosen with the coefficients).
  const auto q0 = root.Find("q0");
  if (q0 && q0->value().is_string()) {
    q0->Choice({"optimise"});
    echo["q0"] = "optimise";
  } else {
    if (q0) {
      if (!q0->value().is_number() && !q0->value().is_array()) {
        q0->Expected(std::to_string(n) + " offsets (one per joint), one offset or \"optimise\"");
      }
      o.q0 = q0->PerJoint(n);
    } else {
      o.q0 = Vec::Zero(n);
      for (int j = 0; j < n; ++j) {
        if (std::isfinite(limits.lower(j))) o.q0(j) = 0.5 * (limits.lower(j) + limits.upper(j));
      }
    }
    echo["q0"] = ToJson(o.q0);
  }
  ParseExcitationEstimate(root.Find("estimate"), o, echo["estimate"]);
  if (const auto e = root.Find("evaluations")) {
    o.evaluations = static_cast<int>(e->Integer(1, 10'000'000));
  }
  echo["evaluations"] = o.evaluations;
  if (const auto s = root.Find("seed")) {
    o.seed = static_cast<std::uint64_t>(s->Integer(0, static_cast<long long>(kMaxExcitationSeed)));
  }
  echo["seed"] = o.seed;
  // What the spec's own checks leave (a given q0 too close to a limit for the
  // sampling allowance), at the path of the member it names.
  AtNode(root, [&] { CheckExcitationInputs(spec.urdf->rigid_body_chain(), limits, o); });
  return spec;
}

void SetExcitationSeed(ExcitationSpec& spec, std::uint64_t seed) {
  if (seed > kMaxExcitationSeed) {
    throw InvalidArgument("seed", "expected a seed in [0, 2^53], found " + std::to_string(seed));
  }
  spec.options.seed = seed;
  spec.resolved["seed"] = seed;
}

}  // namespace tsm
