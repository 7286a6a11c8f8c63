#include "tsm/study/spec_analysis.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/control/law_registry.h"
#include "tsm/spec/design_spec.h"

namespace tsm {
namespace {

std::vector<std::string> UnverifiableBounds(const Analysis& a, const SimulationResolution& res) {
  std::vector<std::string> out;
  for (size_t j = 0; j < a.joints.size(); ++j) {
    const RobustnessBounds& b = a.joints[j].bounds;
    const int i = static_cast<int>(j);
    const struct {
      const char* name;
      double value;
      const SignalResolution& resolution;
      const char* unit;
    } bounds[] = {{"Delta (eq. 33)", b.delta, res.q, "rad"},
                  {"the |q~dot| bound (eq. 41)", b.qdot_error_bound, res.qdot, "rad/s"},
                  {"the |q~| bound (eq. 42)", b.q_error_bound, res.q, "rad"}};
    for (const auto& x : bounds) {
      if (x.value >= x.resolution.At(i)) continue;
      out.push_back("joint " + std::to_string(j + 1) + ": " + x.name + " = " +
                    FormatValue(x.value) + " " + x.unit +
                    " is not verifiable by simulation: below its resolution " +
                    x.resolution.Explain(i, x.unit));
    }
  }
  return out;
}

}  // namespace

SpecAnalysis AnalyzeSpec(const ProblemSpec& spec, bool entry) {
  SpecAnalysis out{Analyze(spec),
                   ModelErrorOnReference(spec),
                   {},
                   ResolutionOf(*spec.reference, spec.q0, spec.qdot0, spec.simulation),
                   {}};
  Analysis& analysis = out.analysis;
  if (!FindLaw(spec.controller.law)->paper_bounds_apply) {  // say whose bounds these are
    analysis.warnings.push_back("the spec's law " + spec.controller.law +
                                " is not covered by the paper's bounds (eqs. 33-42); these are "
                                "the bounds of continuous_tsm (45) with the spec's k1, k2, rho");
  }
  const Vec& f_ref = out.model_error_on_reference;
  if (spec.disturbance.disturbance.level == DisturbanceLevel::kTorque) {
    for (int i = 0; i < spec.dof; ++i) {
      if (f_ref(i) <= spec.disturbance.model_error_bound(i)) continue;
      analysis.warnings.push_back(
          "joint " + std::to_string(i + 1) + ": the model error on the reference alone, |F| = " +
          FormatValue(f_ref(i)) + " N m, exceeds disturbance.model_error_bound = " +
          FormatValue(spec.disturbance.model_error_bound(i)) + " N m (eq. 22 at q = q_d)");
    }
  }
  out.unverifiable = UnverifiableBounds(analysis, out.resolution);
  if (spec.simulation.implementation == Implementation::kSampled) {
    out.certificate = CertifySampled(spec, analysis, spec.simulation, {}, entry);
  }
  return out;
}

}  // namespace tsm
