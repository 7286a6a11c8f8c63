// tsm-tune SPEC.json [-o GAINS.json] [--threads N] [--seed S]
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/gains_file.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/tuning_spec.h"

namespace tsm::cli {

std::string DefaultGainsPath(const ProblemSpec& spec) { return spec.name + ".gains.json"; }

Runner AddTuneCommand(CLI::App& app) {
  struct Options {
    std::string spec, output;
    int threads = 0;
    std::optional<std::uint64_t> seed;
  };
  auto opt = std::make_shared<Options>();
  app.add_option("spec", opt->spec, "Problem spec to tune (JSON)");
  app.add_option("-o,--output", opt->output, "Gains file to write (default: ./NAME.gains.json)");
  app.add_option("--threads", opt->threads,
                 "Threads for the scenarios of a candidate (0: all cores)")
      ->check(CLI::Range(0, 256));
  app.add_option("--seed", opt->seed, "Override tuning.seed");
  return [&app, opt]() {
    if (opt->spec.empty() || !app.get_subcommands().empty()) return -1;
    const ProblemSpec spec = LoadProblemSpec(opt->spec);
    TuningSetup setup = MakeTuningSetup(spec, opt->threads);
    if (opt->seed) {
      setup.options.seed = *opt->seed;
      setup.resolved["seed"] = *opt->seed;
    }
    const std::string out = opt->output.empty() ? DefaultGainsPath(spec) : opt->output;
    CheckWritable(out);  // fail before the search, create nothing
    const TuningResult result = Tune(setup.problem, setup.options);
    std::optional<Evaluation> baseline;
    if (setup.options.start && result.status != TuningStatus::kAnalyticallyInfeasible) {
      baseline = setup.problem.Evaluate(*setup.options.start, &setup.options.verify);
    }
    std::cout << TuningSummary(spec, setup, result, baseline);
    if (result.status == TuningStatus::kAnalyticallyInfeasible) return kExitInfeasible;
    if (result.status != TuningStatus::kOk) return kExitNotFound;
    WriteFileAtomically(out, GainsFileJson(spec, setup, result, baseline).dump(2) + "\n");
    std::cout << "gains written to " << out << "\n";
    return kExitOk;
  };
}

}  // namespace tsm::cli
