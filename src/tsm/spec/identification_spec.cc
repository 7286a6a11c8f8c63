#include "tsm/spec/identification_spec.h"

#include <filesystem>

#include "tsm/json/json_node.h"
#include "tsm/json/json_vec.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

// Huber's threshold for 95 % efficiency on Gaussian noise (Huber 1981).
constexpr double kHuberThreshold = 1.345;

std::string RelativeToSpec(const JsonNode& node) {
  const std::filesystem::path file = node.String();
  if (file.empty()) node.Expected("a file name");
  if (file.is_absolute()) return file.string();
  return (std::filesystem::path(node.file()).parent_path() / file).lexically_normal().string();
}

// A column: its header name (a string) or its 0-based index (an integer).
LogColumn ParseColumn(const JsonNode& node) {
  LogColumn c;
  if (node.value().is_string()) {
    c.name = node.String();
  } else if (node.value().is_number_integer()) {
    c.index = static_cast<int>(node.Integer(0, 100000));
  } else {
    node.Expected("a column name (string) or a 0-based column index (integer)");
  }
  return c;
}

std::vector<LogColumn> ParseColumns(const JsonNode& node, int n) {
  if (node.ArraySize() != static_cast<size_t>(n)) {
    node.Fail("expected " + std::to_string(n) + " columns (one per joint of the model), found " +
              std::to_string(node.ArraySize()));
  }
  std::vector<LogColumn> out;
  for (size_t i = 0; i < node.ArraySize(); ++i) out.push_back(ParseColumn(node.Element(i)));
  return out;
}

LogSpec ParseLog(const JsonNode& node, int n) {
  node.RequireKeys({"file", "columns", "scale", "rows", "header", "tau_held"});
  LogSpec log;
  log.file = RelativeToSpec(node.At("file"));
  const JsonNode cols = node.At("columns");
  cols.RequireKeys({"t", "q", "qdot", "qddot", "tau"});
  log.format.columns.t = ParseColumn(cols.At("t"));
  log.format.columns.q = ParseColumns(cols.At("q"), n);
  log.format.columns.tau = ParseColumns(cols.At("tau"), n);
  if (const auto v = cols.Find("qdot")) log.format.columns.qdot = ParseColumns(*v, n);
  if (const auto v = cols.Find("qddot")) log.format.columns.qddot = ParseColumns(*v, n);
  if (!log.format.columns.qddot.empty() && log.format.columns.qdot.empty()) {
    cols.At("qddot").Fail("a log with qddot needs qdot too");
  }
  if (const auto s = node.Find("scale")) {
    s->RequireKeys({"tau"});
    log.format.tau_scale = s->At("tau").PerJoint(n);
    for (int j = 0; j < n; ++j) {
      if (!(log.format.tau_scale(j) != 0.0)) s->At("tau").Fail("a scale factor must not be 0");
    }
  }
  if (const auto r = node.Find("rows")) {
    if (r->ArraySize() != 2) r->Expected("[first, last] (0-based data rows, inclusive)");
    const long first = r->Element(0).Integer(0, 1'000'000'000);
    const long last = r->Element(1).Integer(0, 1'000'000'000);
    if (first > last)
      r->Fail("first row " + std::to_string(first) + " is after last row " + std::to_string(last));
    log.format.rows = std::make_pair(first, last);
  }
  if (const auto h = node.Find("header")) log.format.header = h->Bool();
  if (const auto h = node.Find("tau_held")) log.format.tau_held = h->Bool();
  return log;
}

std::vector<LogSpec> ParseLogList(const JsonNode& node, int n, bool required) {
  std::vector<LogSpec> out;
  if (required && node.ArraySize() == 0) node.Fail("expected at least one log");
  for (size_t i = 0; i < node.ArraySize(); ++i) out.push_back(ParseLog(node.Element(i), n));
  return out;
}

void ParseEstimate(const std::optional<JsonNode>& node, int n, IdentificationOptions& o,
                   nlohmann::json& echo) {
  std::string parameters = "inertial", friction = "viscous_coulomb", loss = "least_squares";
  double huber = kHuberThreshold;
  if (node) {
    node->RequireKeys({"parameters", "rotor_inertia", "friction", "coulomb_velocity", "refine",
                       "loss", "huber_threshold"});
    if (const auto p = node->Find("parameters")) {
      parameters = p->Choice({"inertial", "link_scale", "payload"});
    }
    if (const auto r = node->Find("rotor_inertia")) o.rotor_inertia = r->Bool();
    if (const auto f = node->Find("friction")) {
      friction = f->Choice({"none", "viscous_coulomb", "viscous_coulomb_offset"});
    }
    if (const auto v = node->Find("coulomb_velocity")) {
      o.coulomb_velocity = v->PerJoint(n);
      for (int j = 0; j < n; ++j) {
        if (!(o.coulomb_velocity(j) >= 0.0))
          v->Fail("expected values >= 0 rad/s (0: the exact sign)");
      }
    }
    if (const auto r = node->Find("refine")) o.refine = r->Bool();
    if (const auto l = node->Find("loss")) loss = l->Choice({"least_squares", "huber"});
    if (const auto c = node->Find("huber_threshold")) {
      if (loss != "huber") c->Fail("huber_threshold needs \"loss\": \"huber\"");
      huber = c->Number();
      if (!(huber > 0.0)) c->Fail("expected a threshold > 0 (in robust standard deviations)");
    }
  }
  o.huber_threshold = loss == "huber" ? huber : 0.0;
  o.parameters = parameters == "inertial"     ? EstimatedParameters::kInertial
                 : parameters == "link_scale" ? EstimatedParameters::kLinkScale
                                              : EstimatedParameters::kPayload;
  o.friction = friction == "none"              ? FrictionColumns::kNone
               : friction == "viscous_coulomb" ? FrictionColumns::kViscousCoulomb
                                               : FrictionColumns::kViscousCoulombOffset;
  echo = {{"parameters", parameters},
          {"rotor_inertia", o.rotor_inertia},
          {"friction", friction},
          {"refine", o.refine},
          {"loss", loss}};
  if (loss == "huber") echo["huber_threshold"] = huber;
  if (o.coulomb_velocity.size()) echo["coulomb_velocity"] = ToJson(o.coulomb_velocity);
}

}  // namespace

IdentificationSpec LoadIdentificationSpec(const std::string& path) {
  return ParseIdentificationSpec(ReadJsonFile(path), path);
}

IdentificationSpec ParseIdentificationSpec(const nlohmann::json& json, const std::string& file) {
  const JsonNode root(json, file);
  root.RequireKeys({"name", "description", "model", "logs", "estimate", "filter", "prior_torque",
                    "disturbance_bound"});
  IdentificationSpec spec;
  spec.file = file;
  nlohmann::json& echo = spec.resolved;
  spec.name = root.At("name").String();
  echo["name"] = spec.name;
  if (const auto d = root.Find("description")) echo["description"] = d->String();

  const UrdfModelSection urdf =
      ParseUrdfModelSection(root.At("model"), "identification", echo["model"], spec.warnings);
  spec.model = urdf.model;
  spec.urdf = urdf.urdf;
  const int n = spec.model->dof();
  spec.options.tip_rotation = spec.urdf->urdf_chain().tip_rotation;  // a payload's frame
  spec.options.tip_translation = spec.urdf->urdf_chain().tip_translation;
  const auto* frictional = dynamic_cast<const FrictionalManipulator*>(spec.model.get());
  spec.friction = frictional ? frictional->friction() : Friction::None(n);

  const JsonNode logs = root.At("logs");
  logs.RequireKeys({"identify", "validate"});
  spec.identify = ParseLogList(logs.At("identify"), n, true);
  if (const auto v = logs.Find("validate")) spec.validate = ParseLogList(*v, n, false);
  echo["logs"] = json.at("logs");

  ParseEstimate(root.Find("estimate"), n, spec.options, echo["estimate"]);
  if (const auto f = root.Find("filter")) {
    f->RequireKeys({"cutoff_hz", "order"});
    spec.filter.cutoff_hz = f->NumberOr("cutoff_hz", spec.filter.cutoff_hz);
    if (!(spec.filter.cutoff_hz > 0.0)) f->At("cutoff_hz").Fail("expected a cutoff > 0 Hz");
    if (const auto o = f->Find("order")) spec.filter.order = static_cast<int>(o->Integer(1, 8));
  }
  echo["filter"] = {{"cutoff_hz", spec.filter.cutoff_hz}, {"order", spec.filter.order}};
  if (const auto w = root.Find("prior_torque")) {
    spec.options.prior_torque = w->Number();
    if (!(spec.options.prior_torque > 0.0)) w->Fail("expected a torque > 0 N·m");
  }
  echo["prior_torque"] = spec.options.prior_torque;
  if (const auto b = root.Find("disturbance_bound")) {
    b->RequireKeys({"statistic", "margin"});
    if (const auto st = b->Find("statistic"))
      spec.bound.statistic = st->Choice({"max", "p999", "p99"});
    if (const auto m = b->Find("margin")) {
      spec.bound.margin = m->Number();
      if (!(spec.bound.margin >= 1.0)) m->Fail("expected a margin >= 1 (a factor on the residual)");
    }
  }
  echo["disturbance_bound"] = {{"statistic", spec.bound.statistic}, {"margin", spec.bound.margin}};
  return spec;
}

}  // namespace tsm
