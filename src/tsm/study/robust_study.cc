#include "tsm/study/robust_study.h"

#include <filesystem>

#include "tsm/control/law_registry.h"
#include "tsm/json/spec_error.h"
#include "tsm/reference/tabulated_reference.h"
#include "tsm/sim/simulator.h"
#include "tsm/spec/design_spec.h"
#include "tsm/spec/engine_spec.h"
#include "tsm/study/spec_certificate.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {
namespace {

/// The settling estimate of eqs. (10) + (8) (reach, then slide) per joint,
/// the largest over the corners of the initial-state box.
std::vector<double> SettlingEstimate(const ProblemSpec& spec, const SamplingConfig& sampling) {
  std::vector<double> worst(spec.dof, 0.0);
  for (double a : {-1.0, 1.0}) {
    for (double b : {-1.0, 1.0}) {
      ProblemSpec corner = spec;
      corner.q0 = spec.q0 + a * sampling.q0_offset;
      corner.qdot0 = spec.qdot0 + b * sampling.qdot0_offset;
      const Analysis an = Analyze(corner);
      for (int j = 0; j < spec.dof; ++j) {
        worst[j] =
            std::max(worst[j], an.joints[j].reach_time_bound + an.joints[j].sliding_time_bound);
      }
    }
  }
  return worst;
}

/// Eqs. (33), (41), (42) per joint for the continuous law, with the
/// settling estimate; empty for other laws or when the margins do not admit
/// the bounds.
std::optional<VariantBounds> AnalyticBounds(const ProblemSpec& spec, const std::string& law,
                                            const SamplingConfig& sampling) {
  if (!FindLaw(law)->paper_bounds_apply) return std::nullopt;
  try {
    const Analysis a = Analyze(spec);
    VariantBounds b;
    for (const JointAnalysis& j : a.joints) {
      b.d_bar.push_back(j.design.d_bar);
      b.delta.push_back(j.bounds.delta);
      b.q_error_bound.push_back(j.bounds.q_error_bound);
      b.qdot_error_bound.push_back(j.bounds.qdot_error_bound);
    }
    b.settling_estimate = SettlingEstimate(spec, sampling);
    return b;
  } catch (const SpecError&) {
    return std::nullopt;
  }
}

/// The certified bound of `law` on `spec` implemented as `impl` (none when continuous), at the
/// noisiest σ a sample draws (ApplySample): a bound that covers every sample.
std::optional<VariantCertificate> SampledCertificate(const ProblemSpec& spec,
                                                     const std::string& law,
                                                     const ImplementationChoice& impl,
                                                     const SamplingConfig& sampling) {
  if (impl.options.implementation != Implementation::kSampled) return std::nullopt;
  ProblemSpec run = spec;
  run.controller.law = law;
  SimulationOptions options = impl.options;
  options.noise_sigma_q = sampling.noise_q_max;
  options.noise_sigma_qdot = sampling.noise_qdot_max;
  VariantCertificate out{options.sample_rate_hz, "", {}, {}, {}};
  try {
    const SpecCertificate c = CertifySampled(run, Analyze(run), options);
    out.reason = c.reason;
    if (!c.certified()) return out;
    for (int j = 0; j < spec.dof; ++j) {
      out.d_bar.push_back(c.d_bar(j));
      out.q_error.push_back(c.joints[j].q_error);
      out.qdot_error.push_back(c.joints[j].qdot_error);
    }
  } catch (const SpecError& e) {  // the margins or the law admit no design (d̄, first domain)
    out.reason = e.what();
  }
  return out;
}

Variant MakeVariant(const ProblemSpec& spec, const std::string& controller, const std::string& law,
                    const ImplementationChoice& impl) {
  Variant v;
  v.controller = law == spec.controller.law ? controller : controller + " " + law;
  v.implementation = impl.label;
  v.loop = MakeClosedLoop(spec, law);
  v.options = impl.options;
  // Every sample of a fixed-step variant asks q_d at the same instants:
  // compute them once (bit for bit the reference's own values).
  const TimeGrid grid = ReferenceInstants(v.options);
  if (!grid.instants.empty()) {
    v.loop.reference =
        std::make_shared<const TabulatedReference>(v.loop.reference, grid.instants, grid.spacing);
  }
  v.thresholds = SpecThresholds(spec);
  return v;
}

/// The resolved spec without the path of a gains file it was given: the
/// same gains from another path are the same study.
nlohmann::json WithoutGainsPath(nlohmann::json resolved) {
  if (resolved.contains("controller")) resolved["controller"].erase("gains_file");
  return resolved;
}

nlohmann::json ControllerJson(const ProblemSpec& spec) {
  return WithoutGainsPath(spec.resolved).at("controller");
}

}  // namespace

std::string GainsLabel(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string();
  const std::string suffix = ".gains";
  if (stem.size() > suffix.size() &&
      stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
    stem.resize(stem.size() - suffix.size());
  }
  return stem;
}

std::vector<ControllerChoice> ControllerChoices(const ProblemSpec& spec,
                                                const std::optional<GainsDocument>& gains,
                                                const std::vector<GainsDocument>& compare) {
  std::vector<ControllerChoice> out;
  out.push_back({gains ? GainsLabel(gains->source) : "spec", spec});
  if (gains) ApplyGains(*gains, out.back().spec);
  for (const GainsDocument& doc : compare) {
    out.push_back({GainsLabel(doc.source), spec});
    ApplyGains(doc, out.back().spec);
    for (size_t i = 0; i + 1 < out.size(); ++i) {
      if (out[i].label == out.back().label)
        out.back().label += " (" + std::to_string(out.size()) + ")";
    }
  }
  return out;
}

RobustStudy MakeRobustStudy(const std::vector<ControllerChoice>& controllers,
                            const RobustnessSetup& setup) {
  const ProblemSpec& spec = controllers.front().spec;
  RobustStudy study;
  study.setup = setup;
  study.declared_bound = spec.disturbance.bound;
  StudyConfig& config = study.config;
  auto add_variant = [&](const ProblemSpec& vspec, const std::string& label, const std::string& law,
                         const ImplementationChoice& impl,
                         const std::optional<VariantCertificate>& certificate) {
    study.variants.push_back(MakeVariant(vspec, label, law, impl));
    const Variant& v = study.variants.back();
    config.variants.push_back({v.label(), v.controller, law, v.implementation,
                               ControllerJson(vspec), v.thresholds.s_band,
                               AnalyticBounds(vspec, law, setup.sampling), certificate});
  };
  const bool name_engines = setup.engines.size() > 1 || setup.engines.front() != "tsm";
  auto add = [&](const ControllerChoice& c, const std::string& law) {
    for (const ImplementationChoice& base : setup.implementations) {
      // Of the nominal model, not the plant: the same on every engine.
      const std::optional<VariantCertificate> certificate =
          SampledCertificate(c.spec, law, base, setup.sampling);
      for (const std::string& engine : setup.engines) {
        ProblemSpec on_engine = c.spec;
        if (engine != on_engine.engine) SelectEngine(on_engine, engine);
        ImplementationChoice impl = base;
        if (name_engines) impl.label += ", " + engine;
        add_variant(on_engine, c.label, law, impl, certificate);
      }
    }
  };
  add(controllers.front(), spec.controller.law);
  for (const std::string& law : setup.laws) add(controllers.front(), law);
  for (size_t i = 1; i < controllers.size(); ++i)
    add(controllers[i], controllers[i].spec.controller.law);
  config.version = TSM_VERSION;
  config.spec = spec.name;
  config.problem = WithoutGainsPath(spec.resolved);
  config.dof = spec.dof;
  config.horizon = spec.simulation.horizon;
  config.final_window = spec.final_window;
  config.robustness = setup.resolved;
  config.samples = setup.samples;
  config.seed = setup.seed;
  config.trace_bins = setup.trace_bins;
  config.worst = setup.worst;
  config.specs = {spec.q_error, spec.qdot_error, spec.settle_deadline, spec.peak_torque_limit,
                  spec.chattering_budget};
  config.disturbance_level = ToString(spec.disturbance.disturbance.level);
  config.declared_bound = spec.disturbance.bound;
  return study;
}

}  // namespace tsm
