#include "tsm/spec/robustness_spec.h"

#include <algorithm>
#include <cmath>

#include "tsm/common/error.h"
#include "tsm/common/format.h"
#include "tsm/control/law_registry.h"
#include "tsm/json/json_node.h"
#include "tsm/json/json_vec.h"
#include "tsm/spec/engine_spec.h"

namespace tsm {
namespace {

/// [lo, hi] from a two-number array.
std::pair<double, double> ParseRange(const JsonNode& node) {
  const std::vector<double> v = node.Numbers();
  if (v.size() != 2 || !(v[0] <= v[1])) node.Expected("[min, max] with min <= max");
  return {v[0], v[1]};
}

void ParseDisturbance(const std::optional<JsonNode>& node, SamplingConfig& c,
                      nlohmann::json& echo) {
  if (node) {
    node->RequireKeys({"families", "amplitude_fraction", "frequency_hz", "max_sinusoids", "band_hz",
                       "band_components"});
    if (const auto f = node->Find("families")) {
      if (f->ArraySize() == 0) f->Expected("a non-empty list of families");
      c.families.clear();
      for (size_t i = 0; i < f->ArraySize(); ++i) {
        const std::string name =
            f->Element(i).Choice({"constant", "sinusoids", "step", "band_limited"});
        c.families.push_back(name == "constant"    ? DisturbanceFamily::kConstant
                             : name == "sinusoids" ? DisturbanceFamily::kSinusoids
                             : name == "step"      ? DisturbanceFamily::kStep
                                                   : DisturbanceFamily::kBandLimited);
      }
    }
    if (const auto a = node->Find("amplitude_fraction")) {
      std::tie(c.amplitude_min, c.amplitude_max) = ParseRange(*a);
    }
    if (const auto f = node->Find("frequency_hz")) {
      std::tie(c.frequency_min_hz, c.frequency_max_hz) = ParseRange(*f);
    }
    if (const auto b = node->Find("band_hz"))
      std::tie(c.band_low_hz, c.band_high_hz) = ParseRange(*b);
    if (const auto m = node->Find("max_sinusoids"))
      c.max_sinusoids = static_cast<int>(m->Integer(1, 64));
    if (const auto m = node->Find("band_components")) {
      c.band_components = static_cast<int>(m->Integer(1, 256));
    }
  }
  nlohmann::json families = nlohmann::json::array();
  for (DisturbanceFamily f : c.families) families.push_back(ToString(f));
  echo = {{"families", families},
          {"amplitude_fraction", {c.amplitude_min, c.amplitude_max}},
          {"frequency_hz", {c.frequency_min_hz, c.frequency_max_hz}},
          {"max_sinusoids", c.max_sinusoids},
          {"band_hz", {c.band_low_hz, c.band_high_hz}},
          {"band_components", c.band_components}};
}

/// A σ: one number (fixed) or [min, max] (drawn per sample), the same on
/// every joint; `fallback` (per joint, fixed) when absent.
void ParseSigma(const std::optional<JsonNode>& node, int n, const Vec& fallback, Vec& lo, Vec& hi,
                nlohmann::json& echo) {
  lo = hi = fallback;
  if (node) {
    if (node->value().is_array()) {
      const auto [a, b] = ParseRange(*node);
      lo = Vec::Constant(n, a);
      hi = Vec::Constant(n, b);
    } else {
      lo = hi = Vec::Constant(n, node->Number());
    }
  }
  echo = {{"min", ToJson(lo)}, {"max", ToJson(hi)}};
}

ImplementationChoice ContinuousChoice(const ProblemSpec& spec) {
  ImplementationChoice c{"continuous", spec.simulation};
  if (spec.simulation.implementation != Implementation::kContinuous) c.options.dt = 1e-4;
  c.options.implementation = Implementation::kContinuous;
  c.options.noise_sigma_q = c.options.noise_sigma_qdot = Vec();
  return c;
}

std::string RateLabel(double rate_hz) { return FormatValue(rate_hz) + " Hz"; }

double ParseRate(const JsonNode& node) {
  const double rate = node.Number();
  if (!(rate > 0.0 && rate <= 1e6)) node.Expected("a sample rate in (0, 1e6] Hz");
  return rate;
}

ImplementationChoice SampledChoice(const ProblemSpec& spec, double rate_hz, double dt) {
  ImplementationChoice c{RateLabel(rate_hz), spec.simulation};
  c.options.implementation = Implementation::kSampled;
  c.options.method = IntegratorMethod::kRk4;
  c.options.sample_rate_hz = rate_hz;
  c.options.dt = dt;
  return c;
}

ImplementationChoice ParseImplementation(const JsonNode& node, const ProblemSpec& spec) {
  if (node.value().is_string()) {
    if (node.String() != "continuous")
      node.Expected("\"continuous\", a sample rate [Hz] or an object");
    return ContinuousChoice(spec);
  }
  if (node.value().is_number()) {
    const double rate = ParseRate(node);
    return SampledChoice(spec, rate, 1.0 / rate);
  }
  node.RequireKeys({"implementation", "sample_rate_hz", "dt"});
  const std::string impl = node.At("implementation").Choice({"continuous", "sampled"});
  ImplementationChoice c;
  if (impl == "continuous") {
    c = ContinuousChoice(spec);
  } else {
    const double rate = ParseRate(node.At("sample_rate_hz"));
    c = SampledChoice(spec, rate, 1.0 / rate);
  }
  if (const auto dt = node.Find("dt")) {
    c.options.dt = dt->Number();
    if (!(c.options.dt > 0.0 && c.options.dt <= c.options.horizon)) {
      dt->Expected("a step in (0, horizon] s");
    }
  }
  return c;
}

nlohmann::json ImplementationEcho(const ImplementationChoice& c) {
  nlohmann::json j = {{"implementation", ToString(c.options.implementation)}, {"dt", c.options.dt}};
  if (c.options.implementation == Implementation::kSampled) {
    j["sample_rate_hz"] = c.options.sample_rate_hz;
  }
  return j;
}

void ParseImplementations(const std::optional<JsonNode>& node, const ProblemSpec& spec,
                          RobustnessSetup& r) {
  if (!node) {
    r.implementations.push_back(
        spec.simulation.implementation == Implementation::kSampled
            ? ImplementationChoice{RateLabel(spec.simulation.sample_rate_hz), spec.simulation}
            : ImplementationChoice{"continuous", spec.simulation});
  } else {
    if (node->ArraySize() == 0) node->Expected("a non-empty list of implementations");
    for (size_t i = 0; i < node->ArraySize(); ++i) {
      r.implementations.push_back(ParseImplementation(node->Element(i), spec));
    }
  }
  nlohmann::json echo = nlohmann::json::array();
  for (const ImplementationChoice& c : r.implementations) echo.push_back(ImplementationEcho(c));
  r.resolved["implementations"] = echo;
}

void ParseEngines(const std::optional<JsonNode>& node, const ProblemSpec& spec,
                  RobustnessSetup& r) {
  if (!node) {
    r.engines = {spec.engine};
  } else {
    if (node->ArraySize() == 0) node->Expected("a non-empty list of engines (tsm | mujoco)");
    for (size_t i = 0; i < node->ArraySize(); ++i) {
      const JsonNode e = node->Element(i);
      const std::string name = e.Choice(EngineNames());
      // Once each (each "mujoco" compiles the model to check it).
      if (std::find(r.engines.begin(), r.engines.end(), name) != r.engines.end()) {
        e.Fail("\"" + name + "\" is listed twice");
      }
      r.engines.push_back(name);
      ProblemSpec check = spec;  // an engine the plant cannot take fails here, at its path
      try {
        SelectEngine(check, r.engines.back());
      } catch (const SpecError& err) {
        e.Fail(err.what());
      }
    }
  }
  if (node) r.resolved["engines"] = r.engines;  // absent: the spec's engine, as before engines
}

void ParseLaws(const std::optional<JsonNode>& node, const ProblemSpec& spec, RobustnessSetup& r) {
  if (node) {
    for (size_t i = 0; i < node->ArraySize(); ++i) {
      const JsonNode law = node->Element(i);
      const std::string name = law.Choice(LawNames());
      if (std::find(r.laws.begin(), r.laws.end(), name) != r.laws.end()) {
        law.Fail("\"" + name + "\" is listed twice");
      }
      try {
        MakeReachingLaw(spec, name);
      } catch (const SpecError& e) {
        law.Fail(std::string("the spec's controller cannot run this law: ") + e.what());
      }
      if (name != spec.controller.law) r.laws.push_back(name);
    }
  }
  r.resolved["laws"] = r.laws;
}

}  // namespace

RobustnessSetup MakeRobustnessSetup(const ProblemSpec& spec) {
  const nlohmann::json empty = nlohmann::json::object();
  const JsonNode node(spec.robustness ? *spec.robustness : empty, spec.file, "/robustness");
  // Keys were checked when the spec was loaded (spec/problem_spec.cc).
  const int n = spec.dof;
  RobustnessSetup r;
  SamplingConfig& c = r.sampling;
  if (const auto s = node.Find("samples"))
    r.samples = static_cast<std::uint64_t>(s->Integer(1, static_cast<long long>(kMaxSamples)));
  if (const auto s = node.Find("seed"))
    r.seed = static_cast<std::uint64_t>(s->Integer(0, static_cast<long long>(kMaxSeed)));
  if (const auto p = node.Find("link_scale_percent")) {
    c.link_scale = p->Number() / 100.0;
    if (!(c.link_scale >= 0.0 && c.link_scale < 1.0)) p->Expected("a percentage in [0, 100)");
  }
  if (const auto t = node.Find("trace_bins")) r.trace_bins = static_cast<int>(t->Integer(1, 10000));
  if (const auto w = node.Find("worst")) r.worst = static_cast<int>(w->Integer(0, 10000));
  r.resolved = {{"samples", r.samples},
                {"seed", r.seed},
                {"link_scale_percent", 100.0 * c.link_scale},
                {"trace_bins", r.trace_bins},
                {"worst", r.worst}};
  ParseDisturbance(node.Find("disturbance"), c, r.resolved["disturbance"]);
  c.q0_offset = c.qdot0_offset = Vec::Zero(n);
  if (const auto box = node.Find("initial_state")) {
    box->RequireKeys({"q", "qdot"});
    c.q0_offset = box->PerJointOr("q", n, 0.0);
    c.qdot0_offset = box->PerJointOr("qdot", n, 0.0);
  }
  r.resolved["initial_state"] = {{"q", ToJson(c.q0_offset)}, {"qdot", ToJson(c.qdot0_offset)}};
  const SimulationOptions& sim = spec.simulation;
  const Vec sq = sim.noise_sigma_q.size() == n ? sim.noise_sigma_q : Vec(Vec::Zero(n));
  const Vec sqd = sim.noise_sigma_qdot.size() == n ? sim.noise_sigma_qdot : Vec(Vec::Zero(n));
  const auto noise = node.Find("measurement_noise");
  if (noise) noise->RequireKeys({"q", "qdot"});
  nlohmann::json& noise_echo = r.resolved["measurement_noise"];
  ParseSigma(noise ? noise->Find("q") : std::nullopt, n, sq, c.noise_q_min, c.noise_q_max,
             noise_echo["q"]);
  ParseSigma(noise ? noise->Find("qdot") : std::nullopt, n, sqd, c.noise_qdot_min, c.noise_qdot_max,
             noise_echo["qdot"]);
  AtNode(node, [&] {
    c.Validate(n);
    return 0;
  });
  ParseImplementations(node.Find("implementations"), spec, r);
  ParseEngines(node.Find("engines"), spec, r);
  ParseLaws(node.Find("laws"), spec, r);
  return r;
}

void ApplyOverrides(const RobustnessOverrides& o, RobustnessSetup& setup) {
  if (o.samples) {
    if (*o.samples < 1 || *o.samples > kMaxSamples) {
      throw InvalidArgument("samples", "expected 1 to " + std::to_string(kMaxSamples) +
                                           " samples, found " + std::to_string(*o.samples));
    }
    setup.samples = *o.samples;
    setup.resolved["samples"] = *o.samples;
  }
  if (o.seed) {
    if (*o.seed > kMaxSeed) {
      throw InvalidArgument("seed",
                            "expected a seed in [0, 2^53], found " + std::to_string(*o.seed));
    }
    setup.seed = *o.seed;
    setup.resolved["seed"] = *o.seed;
  }
  if (o.engines.empty()) return;
  const std::vector<std::string>& names = EngineNames();
  for (size_t i = 0; i < o.engines.size(); ++i) {
    const std::string& e = o.engines[i];
    if (std::find(names.begin(), names.end(), e) == names.end()) {
      throw InvalidArgument("engines",
                            "expected one of " + JoinNames(names) + ", found \"" + e + "\"");
    }
    if (std::find(o.engines.begin(), o.engines.begin() + i, e) != o.engines.begin() + i) {
      throw InvalidArgument("engines", "\"" + e + "\" is given twice");
    }
  }
  setup.engines = o.engines;
  setup.resolved["engines"] = o.engines;
}

}  // namespace tsm
