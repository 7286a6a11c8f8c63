// tsm-tune simulate SPEC.json [--law LAW] [--csv FILE] [--json]
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "tsm/io/atomic_file.h"
#include "tsm/io/trajectory_csv.h"
#include "tsm/report/spec_simulation.h"
#include "tsm/spec/problem_spec.h"

namespace tsm::cli {

Runner AddSimulateCommand(CLI::App& app) {
  struct Options {
    std::string spec, law, csv;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("simulate", "One closed-loop run of the spec's controller");
  cmd->add_option("spec", opt->spec, "Problem spec (JSON)")->required();
  cmd->add_option("--law", opt->law, "Override the spec's law")
      ->check(CLI::IsMember({"discontinuous_tsm", "boundary_layer_tsm", "continuous_tsm"}));
  cmd->add_option("--csv", opt->csv, "Write the trajectory to this CSV file");
  cmd->add_flag("--json", opt->json, "Print JSON instead of a table");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    const ProblemSpec spec = LoadProblemSpec(opt->spec);
    if (!opt->csv.empty()) CheckWritable(opt->csv);  // fail before the run, create nothing
    const SpecSimulation sim = SimulateSpec(spec, opt->law, /*record=*/!opt->csv.empty());
    if (!opt->csv.empty()) WriteFileAtomically(opt->csv, TrajectoryCsv(sim.trajectory));
    if (opt->json) {
      std::cout << ToJson(spec, sim).dump(2) << "\n";
    } else {
      std::cout << FormatSimulationTable(spec, sim);
    }
    return kExitOk;
  };
}

}  // namespace tsm::cli
