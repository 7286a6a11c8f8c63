// tsm-tune analyze SPEC.json [--gains GAINS.json] [--no-entry] [--json]
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "load_spec.h"
#include "tsm/json/json_text.h"
#include "tsm/report/analysis_report.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/problem_spec.h"

namespace tsm::cli {

Runner AddAnalyzeCommand(CLI::App& app) {
  struct Options {
    std::string spec, gains;
    bool json = false, no_entry = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("analyze", "Analytic robustness bounds per joint (eqs. 29-42)");
  cmd->add_option("spec", opt->spec, "Problem spec (JSON)")->required();
  cmd->add_flag("--json", opt->json, "Print JSON instead of a table");
  cmd->add_flag("--no-entry", opt->no_entry,
                "Skip the entry time of the certified bound (most of a sampled spec's run time)");
  cmd->add_option("--gains", opt->gains,
                  "Use the gains of this gains file (from tsm-tune SPEC.json)");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    ProblemSpec spec = LoadSpec(opt->spec);
    if (!opt->gains.empty()) ApplyGainsFile(opt->gains, spec);
    const SpecAnalysis analysis = AnalyzeSpec(spec, !opt->no_entry);
    if (opt->json) {
      std::cout << JsonText(ToJson(spec, analysis), 2) << "\n";
    } else {
      std::cout << FormatSpecAnalysis(spec, analysis);
    }
    return kExitOk;
  };
}

}  // namespace tsm::cli
