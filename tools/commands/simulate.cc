// tsm-tune simulate SPEC.json [--law LAW] [--csv FILE] [--json] [--check-convergence]
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "tsm/control/law_registry.h"
#include "tsm/io/atomic_file.h"
#include "tsm/io/trajectory_csv.h"
#include "tsm/report/convergence_report.h"
#include "tsm/report/simulation_report.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/problem_spec.h"

namespace tsm::cli {

Runner AddSimulateCommand(CLI::App& app) {
  struct Options {
    std::string spec, law, csv, gains;
    bool json = false, check_convergence = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("simulate", "One closed-loop run of the spec's controller");
  cmd->add_option("spec", opt->spec, "Problem spec (JSON)")->required();
  cmd->add_option("--law", opt->law, "Override the spec's law")->check(CLI::IsMember(LawNames()));
  cmd->add_option("--csv", opt->csv, "Write the trajectory to this CSV file");
  cmd->add_flag("--json", opt->json, "Print JSON instead of a table");
  cmd->add_option("--gains", opt->gains,
                  "Use the gains of this gains file (from tsm-tune SPEC.json)");
  cmd->add_flag("--check-convergence", opt->check_convergence,
                "Rerun at half the integration step and report which metrics changed");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    ProblemSpec spec = LoadProblemSpec(opt->spec);
    if (!opt->gains.empty()) ApplyGainsFile(opt->gains, spec);
    if (!opt->csv.empty()) CheckWritable(opt->csv);  // fail before the run, create nothing
    const SpecSimulation sim = SimulateSpec(spec, opt->law, /*record=*/!opt->csv.empty());
    if (!opt->csv.empty()) WriteFileAtomically(opt->csv, TrajectoryCsv(sim.trajectory));
    std::optional<ConvergenceCheck> check;
    if (opt->check_convergence) check = CheckConvergence(spec, sim);
    if (opt->json) {
      nlohmann::json out = ToJson(spec, sim);
      if (check) out["convergence"] = ToJson(*check);
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << FormatSimulationTable(spec, sim);
      if (check) std::cout << FormatConvergence(*check);
    }
    return kExitOk;
  };
}

}  // namespace tsm::cli
