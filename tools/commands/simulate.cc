// tsm-tune simulate SPEC.json [--law LAW] [--engine E] [--csv FILE] [--json]
//                   [--check-convergence] [--compare-engines] [--scenario FILE]
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "load_spec.h"
#include "tsm/control/law_registry.h"
#include "tsm/io/atomic_file.h"
#include "tsm/io/scenario_json.h"
#include "tsm/io/trajectory_csv.h"
#include "tsm/json/json_text.h"
#include "tsm/report/convergence_report.h"
#include "tsm/report/engine_comparison.h"
#include "tsm/report/simulation_report.h"
#include "tsm/spec/engine_spec.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/problem_spec.h"

namespace tsm::cli {
namespace {

int CompareEngines(ProblemSpec spec, const std::string& law, bool json) {
  std::vector<EngineRun> runs;
  for (const std::string& engine : EngineNames()) {
    SelectEngine(spec, engine);
    runs.push_back({engine, SimulateSpec(spec, law, /*record=*/false)});
  }
  if (json) {
    nlohmann::json out = nlohmann::json::object();
    for (const EngineRun& r : runs) out[r.engine] = ToJson(spec, r.sim);
    std::cout << JsonText(out, 2) << "\n";
  } else {
    std::cout << FormatEngineComparison(spec, runs);
  }
  return kExitOk;
}

}  // namespace

Runner AddSimulateCommand(CLI::App& app) {
  struct Options {
    std::string spec, law, csv, gains, engine, scenario;
    bool json = false, check_convergence = false, compare_engines = false;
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
  cmd->add_option("--engine", opt->engine, "Plant engine (overrides plant.engine)")
      ->check(CLI::IsMember(EngineNames()));
  cmd->add_flag("--compare-engines", opt->compare_engines,
                "Run on every engine (tsm, mujoco) and print them side by side");
  cmd->add_option("--scenario", opt->scenario,
                  "Run under this scenario (a falsifier's worst.json): plant, disturbance, "
                  "initial state and noise")
      ->excludes("--law")
      ->excludes("--compare-engines")
      ->excludes("--check-convergence");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    ProblemSpec spec = LoadSpec(opt->spec);
    if (!opt->gains.empty()) ApplyGainsFile(opt->gains, spec);
    if (!opt->engine.empty()) SelectEngine(spec, opt->engine);
    if (opt->compare_engines) return CompareEngines(spec, opt->law, opt->json);
    if (!opt->csv.empty()) CheckWritable(opt->csv);  // fail before the run, create nothing
    const bool record = !opt->csv.empty();
    const SpecSimulation sim =
        opt->scenario.empty()
            ? SimulateSpec(spec, opt->law, record)
            : SimulateSample(spec, ToSample(ReadScenarioFile(opt->scenario, spec.dof)), record);
    if (!opt->csv.empty()) WriteFileAtomically(opt->csv, TrajectoryCsv(sim.trajectory));
    std::optional<ConvergenceCheck> check;
    if (opt->check_convergence) check = CheckConvergence(spec, sim);
    if (opt->json) {
      nlohmann::json out = ToJson(spec, sim);
      if (check) out["convergence"] = ToJson(*check);
      std::cout << JsonText(out, 2) << "\n";
    } else {
      std::cout << FormatSimulationTable(spec, sim);
      if (check) std::cout << FormatConvergence(*check);
    }
    return kExitOk;
  };
}

}  // namespace tsm::cli
