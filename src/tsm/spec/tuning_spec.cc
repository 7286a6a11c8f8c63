#include "tsm/spec/tuning_spec.h"

#include <algorithm>
#include <cmath>

#include "tsm/control/law_registry.h"
#include "tsm/control/sliding_surface.h"
#include "tsm/json/json_node.h"
#include "tsm/json/json_vec.h"
#include "tsm/spec/design_spec.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

Interval ParseInterval(const std::optional<JsonNode>& node, Interval fallback) {
  if (!node) return fallback;
  const std::vector<double> v = node->Numbers();
  if (v.size() != 2 || !(v[0] <= v[1])) node->Expected("[lo, hi] with lo <= hi");
  return {v[0], v[1]};
}

// The margin η called `name` ("eta1", "eta2"; a LawParameter's margin).
const Vec& Margin(const ProblemSpec& spec, const std::string& name) {
  return name == "eta1" ? spec.eta1 : name == "eta2" ? spec.eta2 : spec.eta3;
}

// Where an interval for `p` must lie, and why: above its margin when the
// paper's bounds apply (eqs. 29, 30, 40), else inside its declared range;
// infinite ends are capped at `cap` so that a log scale stays finite.
struct Allowed {
  double lo, hi;
  std::string why;
};

Allowed AllowedInterval(const LawParameter& p, const ProblemSpec& spec, bool paper, double cap) {
  const bool margin = paper && !p.margin.empty();
  Allowed a{margin ? std::max(p.lo, Margin(spec, p.margin).maxCoeff()) : p.lo,
            std::isinf(p.hi) ? cap : p.hi, ""};
  if (margin) {
    a.why = p.name + " > " + p.margin;
  } else if (std::isinf(p.hi)) {
    a.why = p.name + " > " + FormatValue(p.lo);
  } else {
    a.why = FormatValue(p.lo) + " < " + p.name + " < " + FormatValue(p.hi);
  }
  return a;
}

SearchBox ParseBox(const std::optional<JsonNode>& node, const ProblemSpec& spec,
                   const LawDescriptor& law, nlohmann::json& echo) {
  // Defaults: the law's declared boxes, above the margins the paper's bounds
  // need (k1 > η1, k2 > η2); β > η3 and 1 < γ < 2 for the surface.
  std::vector<std::pair<LawParameter, Allowed>> params;
  SearchBox box;
  for (const LawParameter& p : law.parameters) {
    params.emplace_back(p, AllowedInterval(p, spec, law.paper_bounds_apply, 1e9));
    box[p.name] = law.paper_bounds_apply && !p.margin.empty()
                      ? Interval{1.05 * Margin(spec, p.margin).maxCoeff(), p.box.hi}
                      : p.box;
  }
  const LawParameter& beta = SlidingSurface::Parameters()[0];
  const LawParameter& gamma = SlidingSurface::Parameters()[1];
  params.emplace_back(beta, Allowed{spec.eta3.maxCoeff(), 1e6, "beta > eta3"});
  params.emplace_back(gamma, AllowedInterval(gamma, spec, false, 2.0));
  box["beta"] = {1.2 * spec.eta3.maxCoeff(), std::max(2.0, 2.0 * spec.eta3.maxCoeff())};
  box["gamma"] = gamma.box;
  std::vector<std::string> keys;
  for (const auto& [p, allowed] : params) keys.push_back(p.name);
  if (node) {
    node->RequireKeys(keys);
    for (const std::string& key : keys) box[key] = ParseInterval(node->Find(key), box[key]);
  }
  const JsonNode where = node ? *node : JsonNode(echo, spec.file, "/tuning/box");
  echo = nlohmann::json::object();
  for (const auto& [p, a] : params) {
    const Interval& in = box[p.name];
    if (!(in.lo > a.lo && in.hi < a.hi)) {
      throw SpecError(spec.file, where.path() + "/" + p.name,
                      "expected an interval inside (" + FormatValue(a.lo) + ", " +
                          FormatValue(a.hi) + ") (" + a.why + "), found [" + FormatValue(in.lo) +
                          ", " + FormatValue(in.hi) + "]");
    }
    echo[p.name] = {in.lo, in.hi};
  }
  return box;
}

ObjectiveWeights ParseObjective(const std::optional<JsonNode>& node, nlohmann::json& echo) {
  const std::vector<std::string> names = ObjectiveNames(true);
  ObjectiveWeights w;
  if (!node) {
    w = ObjectiveWeights::Only(Metric::kPeakTorque);
  } else if (node->value().is_string()) {
    w = ObjectiveWeights::Only(*ObjectiveNamed(node->Choice(names)));
  } else {
    node->RequireKeys(names);
    for (const std::string& name : names) {
      const double weight = node->NumberOr(name, 0.0);
      if (weight < 0.0) node->At(name).Expected("a non-negative weight");
      w.Set(*ObjectiveNamed(name), weight);
    }
    if (w.terms().empty()) node->Expected("non-negative weights, at least one > 0");
  }
  echo = nlohmann::json::object();
  for (const std::string& name : names) echo[name] = w.Of(*ObjectiveNamed(name));
  return w;
}

Disturbance ScenarioDisturbance(const std::string& kind, double omega, const ProblemSpec& spec) {
  Disturbance d;
  d.level = spec.disturbance.disturbance.level;
  const Vec& bound = spec.disturbance.bound;
  const int n = spec.dof;
  if (kind == "spec") {
    d = spec.disturbance.disturbance;
  } else if (kind == "constant_plus") {
    d.signals = {std::make_shared<const ConstantDisturbance>(bound)};
  } else if (kind == "constant_minus") {
    d.signals = {std::make_shared<const ConstantDisturbance>(Vec(-bound))};
  } else if (kind == "sinusoid") {
    d.signals = {
        std::make_shared<const SinusoidDisturbance>(bound, Vec::Constant(n, omega), Vec::Zero(n))};
  }
  return d;
}

Scenario ParseScenario(const JsonNode& node, const ProblemSpec& spec, nlohmann::json& echo) {
  node.RequireKeys({"name", "disturbance", "omega", "initial_state", "link_scale"});
  Scenario s;
  const std::string kind =
      node.Has("disturbance")
          ? node.At("disturbance")
                .Choice({"spec", "constant_plus", "constant_minus", "sinusoid", "none"})
          : "spec";
  const double omega = node.NumberOr("omega", 1.0);
  s.name = node.Has("name") ? node.At("name").String() : kind;
  s.disturbance = ScenarioDisturbance(kind, omega, spec);
  s.q0 = spec.q0;
  s.qdot0 = spec.qdot0;
  if (const auto init = node.Find("initial_state")) {
    init->RequireKeys({"q", "qdot"});
    s.q0 = init->PerJointOr("q", spec.dof, 0.0);
    if (!init->Has("q")) s.q0 = spec.q0;
    s.qdot0 = init->PerJointOr("qdot", spec.dof, 0.0);
  }
  s.plant = spec.plant;
  Vec scale = Vec::Ones(spec.dof);
  if (const auto ls = node.Find("link_scale")) {
    scale = ls->PerJoint(spec.dof);
    for (int i = 0; i < spec.dof; ++i) {
      if (!(scale(i) > 0.0)) ls->Expected("factors > 0");
    }
    s.plant = std::shared_ptr<const Manipulator>(spec.plant->WithScaledLinks(scale));
  }
  echo = {{"name", s.name},
          {"disturbance", kind},
          {"omega", omega},
          {"initial_state", {{"q", ToJson(s.q0)}, {"qdot", ToJson(s.qdot0)}}},
          {"link_scale", ToJson(scale)}};
  return s;
}

std::vector<Scenario> ParseScenarios(const std::optional<JsonNode>& node, const ProblemSpec& spec,
                                     nlohmann::json& echo) {
  echo = nlohmann::json::array();
  std::vector<Scenario> out;
  if (!node) {  // the four required scenarios
    const nlohmann::json defaults = nlohmann::json::parse(R"([
      {"name": "spec_disturbance", "disturbance": "spec"},
      {"name": "constant_plus_bound", "disturbance": "constant_plus"},
      {"name": "constant_minus_bound", "disturbance": "constant_minus"},
      {"name": "sinusoid_at_bound", "disturbance": "sinusoid", "omega": 1.0}])");
    for (size_t i = 0; i < defaults.size(); ++i) {
      nlohmann::json e;
      out.push_back(ParseScenario(
          JsonNode(defaults[i], spec.file, "/tuning/scenarios/" + std::to_string(i)), spec, e));
      echo.push_back(e);
    }
    return out;
  }
  if (node->ArraySize() == 0) node->Expected("at least one scenario");
  for (size_t i = 0; i < node->ArraySize(); ++i) {
    nlohmann::json e;
    out.push_back(ParseScenario(node->Element(i), spec, e));
    echo.push_back(e);
  }
  return out;
}

// tuning.deployment: the spec's simulation, sampled at its rate with its
// controller effects.
std::optional<SimulationOptions> ParseDeployment(const std::optional<JsonNode>& node,
                                                 const ProblemSpec& spec, nlohmann::json& echo) {
  if (!node) return std::nullopt;
  node->RequireKeys({"sample_rate_hz", "delay", "quantization", "velocity_estimate",
                     "torque_rate_limit", "certified"});
  SimulationOptions o = spec.simulation;
  o.implementation = Implementation::kSampled;
  o.method = IntegratorMethod::kRk4;
  o.hardware = ControllerHardwareOptions();
  const JsonNode rate = node->At("sample_rate_hz");
  o.sample_rate_hz = rate.Number();
  AtNode(rate, [&] { RequireOpenInterval("sample_rate_hz", o.sample_rate_hz, 0.0, 1e7); });
  echo = {{"sample_rate_hz", o.sample_rate_hz}};
  ParseControllerHardware(*node, spec.dof, o, echo);
  AtNode(*node, [&] {
    o.Validate();
    o.hardware.Validate(spec.dof);
  });
  return o;
}

// tuning.objectives (2 to 4 distinct metrics) and tuning.pareto {population,
// generations}; q_error_bound where `implementation` gives it a value.
std::optional<ParetoTuningOptions> ParsePareto(const JsonNode& tuning, const LawDescriptor& law,
                                               const SimulationOptions& implementation, int dof,
                                               nlohmann::json& echo) {
  const std::optional<JsonNode> list = tuning.Find("objectives");
  const std::optional<JsonNode> pareto = tuning.Find("pareto");
  if (!list) {
    if (pareto) pareto->Fail("pareto needs \"objectives\": a list of 2 to 4 metrics");
    return std::nullopt;
  }
  ParetoTuningOptions o;
  const size_t n = list->ArraySize();
  if (n < 2 || n > 4) list->Expected("a list of 2 to 4 metrics");
  for (size_t i = 0; i < n; ++i) {
    const JsonNode item = list->Element(i);
    const Metric m = *ObjectiveNamed(item.Choice(ObjectiveNames(false)));
    if (std::find(o.objectives.begin(), o.objectives.end(), m) != o.objectives.end()) {
      item.Fail("\"" + ObjectiveName(m) + "\" is listed twice");
    }
    if (m == Metric::kQErrorBound) {
      const std::string why = QErrorBoundUnavailable(law, implementation, dof);
      if (!why.empty()) item.Fail(why);
    }
    o.objectives.push_back(m);
  }
  if (pareto) {
    pareto->RequireKeys({"population", "generations"});
    if (pareto->Has("population")) {
      const JsonNode pop = pareto->At("population");
      o.population = static_cast<int>(pop.Integer(8, 100000));
      if (o.population % 4 != 0) pop.Expected("a multiple of 4 (NSGA-II's tournament)");
    }
    if (pareto->Has("generations")) {
      o.generations = static_cast<int>(pareto->At("generations").Integer(1, 100000));
    }
  }
  echo["objectives"] = nlohmann::json::array();
  for (Metric m : o.objectives) echo["objectives"].push_back(ObjectiveName(m));
  echo["pareto"] = {{"population", o.population}, {"generations", o.generations}};
  return o;
}

std::optional<FalsifyRounds> ParseFalsifyRounds(const std::optional<JsonNode>& node,
                                                nlohmann::json& echo) {
  if (!node) return std::nullopt;
  node->RequireKeys({"rounds", "budget", "family", "segments"});
  FalsifyRounds f;
  if (node->Has("rounds")) f.rounds = static_cast<int>(node->At("rounds").Integer(1, 50));
  if (node->Has("budget")) f.budget = static_cast<int>(node->At("budget").Integer(10, 10000000));
  if (node->Has("family"))
    f.family = *ParseFalsifyFamily(node->At("family").Choice(FalsifyFamilyNames()));
  if (node->Has("segments")) f.segments = static_cast<int>(node->At("segments").Integer(1, 64));
  echo = {{"rounds", f.rounds},
          {"budget", f.budget},
          {"family", ToString(f.family)},
          {"segments", f.segments}};
  return f;
}

}  // namespace

const std::vector<std::string>& TuningKeys() {
  static const std::vector<std::string> kKeys = {"box",
                                                 "objective",
                                                 "scenarios",
                                                 "shared_gains",
                                                 "seed",
                                                 "global_method",
                                                 "early_stop",
                                                 "population",
                                                 "bound_coordinates",
                                                 "global_evaluations",
                                                 "starts",
                                                 "local_evaluations",
                                                 "polish_evaluations",
                                                 "spec_step_selection",
                                                 "ceres_iterations",
                                                 "time_budget_s",
                                                 "search_dt",
                                                 "deployment",
                                                 "objectives",
                                                 "pareto",
                                                 "falsify"};
  return kKeys;
}

std::optional<Gains> SpecGains(const ProblemSpec& spec) {
  const ControllerSpec& c = spec.controller;
  Gains g{c.law, {}, c.beta, c.gamma};
  for (const LawParameter& p : FindLaw(c.law)->parameters) {
    const Vec* v = c.Find(p.name);
    if (!v) return std::nullopt;
    g.law_gains[p.name] = *v;
  }
  return g;
}

TuningSetup MakeTuningSetup(const ProblemSpec& spec, int threads) {
  TuningSetup t;
  static const nlohmann::json kEmpty = nlohmann::json::object();
  const nlohmann::json& raw = spec.tuning ? *spec.tuning : kEmpty;
  const JsonNode node(raw, spec.file, "/tuning");
  node.RequireKeys(TuningKeys());
  nlohmann::json& echo = t.resolved;
  TuningProblem& p = t.problem;
  TuningOptions& o = t.options;
  p.law = FindLaw(spec.controller.law);
  p.nominal = spec.nominal;
  p.reference = spec.reference;
  p.torque_limit = spec.torque_limit;
  p.d_bar = LumpedDisturbanceBound(spec);
  p.region_radius = spec.disturbance.region_radius;
  p.eta1 = spec.eta1;
  p.eta2 = spec.eta2;
  p.eta3 = spec.eta3;
  p.specs = {spec.q_error, spec.qdot_error, spec.settle_deadline, spec.peak_torque_limit,
             spec.chattering_budget};
  p.weights = ParseObjective(node.Find("objective"), echo["objective"]);
  p.scenarios = ParseScenarios(node.Find("scenarios"), spec, echo["scenarios"]);
  p.final_window = spec.final_window;
  p.hf_cutoff_hz = spec.hf_cutoff_hz;
  p.pool = std::make_shared<ThreadPool>(ThreadCount(threads));
  o.box = ParseBox(node.Find("box"), spec, *p.law, echo["box"]);
  o.shared_gains = node.Has("shared_gains") ? node.At("shared_gains").Bool() : true;
  o.seed = static_cast<std::uint64_t>(node.Has("seed") ? node.At("seed").Integer(0, 1LL << 53) : 0);
  if (node.Has("global_method")) {
    o.global_method = *ParseGlobalMethod(node.At("global_method").Choice(GlobalMethodNames()));
  }
  o.population = static_cast<int>(node.Has("population") ? node.At("population").Integer(5, 100000)
                                                         : o.population);
  o.early_stop = node.Has("early_stop") ? node.At("early_stop").Bool() : o.early_stop;
  o.bound_coordinates =
      node.Has("bound_coordinates") ? node.At("bound_coordinates").Bool() : o.bound_coordinates;
  o.global_evaluations = static_cast<int>(node.Has("global_evaluations")
                                              ? node.At("global_evaluations").Integer(1, 1000000)
                                              : o.global_evaluations);
  o.starts = static_cast<int>(node.Has("starts") ? node.At("starts").Integer(1, 64) : o.starts);
  if (o.starts > o.global_evaluations) {
    node.At("starts").Expected("at most global_evaluations (" +
                               std::to_string(o.global_evaluations) + ") starts");
  }
  o.local_evaluations = static_cast<int>(node.Has("local_evaluations")
                                             ? node.At("local_evaluations").Integer(0, 1000000)
                                             : o.local_evaluations);
  o.polish_evaluations = static_cast<int>(node.Has("polish_evaluations")
                                              ? node.At("polish_evaluations").Integer(0, 1000000)
                                              : o.polish_evaluations);
  o.spec_step_selection = node.Has("spec_step_selection") ? node.At("spec_step_selection").Bool()
                                                          : o.spec_step_selection;
  o.ceres_iterations =
      static_cast<int>(node.Has("ceres_iterations") ? node.At("ceres_iterations").Integer(0, 1000)
                                                    : o.ceres_iterations);
  o.time_budget_s = node.NumberOr("time_budget_s", o.time_budget_s);
  if (!(o.time_budget_s > 0.0)) node.At("time_budget_s").Expected("a time budget > 0 s");
  o.start = SpecGains(spec);

  // Search at a coarser step in the continuous implementation; verify at the
  // spec's own step and at half of it, in the deployment when there is one.
  t.deployment = ParseDeployment(node.Find("deployment"), spec, echo["deployment"]);
  if (t.deployment) {
    const std::optional<JsonNode> certified = node.At("deployment").Find("certified");
    p.require_certificate = certified && certified->Bool();
    echo["deployment"]["certified"] = p.require_certificate;
  }
  if (!t.deployment) echo.erase("deployment");
  const SimulationOptions& simulated = t.deployment ? *t.deployment : spec.simulation;
  t.pareto = ParsePareto(node, *p.law, simulated, spec.dof, echo);
  t.falsify = ParseFalsifyRounds(node.Find("falsify"), echo["falsify"]);
  if (!t.falsify) echo.erase("falsify");
  if (t.falsify && t.pareto)
    node.At("falsify").Fail("falsification rounds are for the single-objective tuning");
  const bool sampled = simulated.implementation == Implementation::kSampled;
  p.simulation = simulated;
  const double search_dt =
      node.NumberOr("search_dt", sampled ? spec.simulation.dt : std::max(spec.simulation.dt, 5e-4));
  if (!(search_dt > 0.0 && search_dt <= spec.simulation.horizon))
    node.At("search_dt").Expected("a step in (0, horizon] s");
  p.simulation.dt = search_dt;
  p.simulation.min_step = std::min(p.simulation.min_step, search_dt / 2.0);
  o.verify = simulated;
  o.verify_fine = simulated;
  o.verify_fine.dt = simulated.dt / 2.0;
  o.verify_fine.min_step = std::min(o.verify_fine.min_step, o.verify_fine.dt / 2.0);
  echo["shared_gains"] = o.shared_gains;
  echo["seed"] = o.seed;
  echo["global_method"] = ToString(o.global_method);
  echo["early_stop"] = o.early_stop;
  echo["population"] = o.population;
  echo["bound_coordinates"] = o.bound_coordinates;
  echo["global_evaluations"] = o.global_evaluations;
  echo["starts"] = o.starts;
  echo["local_evaluations"] = o.local_evaluations;
  echo["polish_evaluations"] = o.polish_evaluations;
  // Only when on: the gains files of specs without it read as before.
  if (o.spec_step_selection) echo["spec_step_selection"] = true;
  echo["ceres_iterations"] = o.ceres_iterations;
  echo["time_budget_s"] = o.time_budget_s;
  echo["search_dt"] = search_dt;
  return t;
}

void SetSeed(std::uint64_t seed, TuningSetup& setup) {
  setup.options.seed = seed;
  setup.resolved["seed"] = seed;
}

}  // namespace tsm
