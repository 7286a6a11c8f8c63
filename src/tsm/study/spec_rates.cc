#include "tsm/study/spec_rates.h"

#include "tsm/control/law_registry.h"
#include "tsm/json/spec_error.h"
#include "tsm/spec/design_spec.h"
#include "tsm/spec/tuning_spec.h"

namespace tsm {

SpecRates::SpecRates(const ProblemSpec& spec, const std::string& gains_source,
                     const SpecRatesOptions& options)
    : spec_(spec), options_(options) {
  const std::optional<Gains> gains = SpecGains(spec);
  if (!gains) {
    throw SpecError(spec.file, "/controller",
                    "the controller lacks a parameter of its law " + spec.controller.law +
                        "; give them in the spec or with --gains");
  }
  const TuningSetup setup = MakeTuningSetup(spec, 1);  // checks the tuning section now
  context_.spec = spec.name;
  context_.gains = gains_source;
  context_.gains_values = *gains;
  context_.q_error = spec.q_error;
  context_.qdot_error = spec.qdot_error;
  if (FindLaw(gains->law)->paper_bounds_apply) context_.bounds = Analyze(spec, *gains);
  context_.sampled = setup.deployment ? setup.resolved["deployment"] : spec.resolved["simulation"];
  context_.tolerance = RateSweepOptions{}.tolerance;
}

RateSweep SpecRates::Run() const {
  const TuningSetup setup = MakeTuningSetup(spec_, options_.threads);
  RateSweepOptions o;
  o.rates_hz = options_.rates_hz;
  o.certify = options_.certify;
  o.stop = options_.stop;
  o.progress = options_.progress;
  return SweepRates(setup.problem, context_.gains_values,
                    MakeRateSweepBase(spec_, setup.deployment), o);
}

}  // namespace tsm
