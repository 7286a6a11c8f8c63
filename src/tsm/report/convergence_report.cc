#include "tsm/report/convergence_report.h"

#include "tsm/report/text_table.h"

namespace tsm {

nlohmann::json ToJson(const ConvergenceCheck& check) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const MetricConvergence& m : check.metrics) {
    metrics.push_back({{"metric", m.metric},
                       {"joint", m.joint + 1},
                       {"value", m.value},
                       {"value_half_step", m.value_half_step},
                       {"tolerance", m.tolerance},
                       {"converged", m.converged}});
  }
  return {{"dt", check.dt},
          {"dt_half", check.dt_half},
          {"all_converged", check.all_converged()},
          {"metrics", metrics}};
}

std::string FormatConvergence(const ConvergenceCheck& check) {
  std::string out = "step-halving check (dt " + FormatNumber(check.dt) + " vs " +
                    FormatNumber(check.dt_half) + " s): ";
  std::string bad;
  for (const MetricConvergence& m : check.metrics) {
    if (!m.converged) {
      bad += "\n  NOT converged: " + m.metric + " joint " + std::to_string(m.joint + 1) + ": " +
             FormatNumber(m.value) + " vs " + FormatNumber(m.value_half_step);
    }
  }
  return out + (bad.empty() ? "every metric converged\n" : bad.substr(1) + "\n");
}

}  // namespace tsm
