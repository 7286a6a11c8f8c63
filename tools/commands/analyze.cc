// tsm-tune analyze SPEC.json [--json]
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "tsm/common/format.h"
#include "tsm/control/law_registry.h"
#include "tsm/report/analysis.h"
#include "tsm/spec/design_spec.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/json_vec.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/rate_sweep.h"

namespace tsm::cli {

Runner AddAnalyzeCommand(CLI::App& app) {
  struct Options {
    std::string spec, gains;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("analyze", "Analytic robustness bounds per joint (eqs. 29-42)");
  cmd->add_option("spec", opt->spec, "Problem spec (JSON)")->required();
  cmd->add_flag("--json", opt->json, "Print JSON instead of a table");
  cmd->add_option("--gains", opt->gains,
                  "Use the gains of this gains file (from tsm-tune SPEC.json)");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    ProblemSpec spec = LoadProblemSpec(opt->spec);
    if (!opt->gains.empty()) ApplyGainsFile(opt->gains, spec);
    Analysis analysis = Analyze(spec);
    if (!FindLaw(spec.controller.law)->paper_bounds_apply) {  // say whose bounds these are
      analysis.warnings.push_back("the spec's law " + spec.controller.law +
                                  " is not covered by the paper's bounds (eqs. 33-42); these are "
                                  "the bounds of continuous_tsm (45) with the spec's k1, k2, rho");
    }
    const Vec f_ref = ModelErrorOnReference(spec);
    if (spec.disturbance.disturbance.level == DisturbanceLevel::kTorque) {
      for (int i = 0; i < spec.dof; ++i) {
        if (f_ref(i) <= spec.disturbance.model_error_bound(i)) continue;
        analysis.warnings.push_back(
            "joint " + std::to_string(i + 1) + ": the model error on the reference alone, |F| = " +
            FormatValue(f_ref(i)) + " N m, exceeds disturbance.model_error_bound = " +
            FormatValue(spec.disturbance.model_error_bound(i)) + " N m (eq. 22 at q = q_d)");
      }
    }
    std::vector<SampledDataEstimate> estimate;
    if (spec.simulation.implementation == Implementation::kSampled) {
      estimate = SampledDataEstimates(spec, analysis, spec.simulation);
    }
    if (opt->json) {
      nlohmann::json out = ToJson(analysis);
      if (!estimate.empty()) {
        out["sampled_data_estimate"] = {{"sample_rate_hz", spec.simulation.sample_rate_hz},
                                        {"joints", ToJson(estimate)},
                                        {"note", kSampledDataEstimateNote}};
      }
      out["spec"] = spec.name;
      out["d_bar_region"] = DisturbanceRegionJson(spec);
      out["model_error_on_reference"] = ToJson(f_ref);
      out["resolved_spec"] = spec.resolved;
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << FormatAnalysisTable(spec, analysis);
      for (size_t j = 0; j < estimate.size(); ++j) {
        std::cout << "sampled-data estimate at " << spec.simulation.sample_rate_hz << " Hz, joint "
                  << j + 1 << ": "
                  << (estimate[j].converged
                          ? "|s| <= " + FormatShort(estimate[j].delta) +
                                ", |q~| <= " + FormatShort(estimate[j].q_bound)
                          : std::string("none (no fixed point: the rate is too low)"))
                  << "\n";
      }
      if (!estimate.empty()) std::cout << "  (" << kSampledDataEstimateNote << ")\n";
    }
    return kExitOk;
  };
}

}  // namespace tsm::cli
