// tsm-tune SPEC.json [-o GAINS.json] [--threads N] [--seed S] [--tuning KEY=VALUE]...
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "load_spec.h"
#include "option_values.h"
#include "progress.h"
#include "tsm/common/error.h"
#include "tsm/common/format.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/json/spec_error.h"
#include "tsm/report/pareto_report.h"
#include "tsm/report/tuning_report.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/sections.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/study/pareto_file.h"
#include "tsm/study/spec_pareto.h"
#include "tsm/study/spec_tuning.h"

namespace tsm::cli {

std::string DefaultGainsPath(const ProblemSpec& spec) { return spec.name + ".gains.json"; }

void OverrideTuning(ProblemSpec& spec, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  const std::string key = assignment.substr(0, eq);
  const std::vector<std::string>& keys = TuningKeys();
  if (eq == std::string::npos || std::find(keys.begin(), keys.end(), key) == keys.end()) {
    throw InvalidArgument(
        "--tuning",
        "\"" + assignment + "\": expected KEY=VALUE with KEY one of " + JoinNames(keys));
  }
  const std::string text = assignment.substr(eq + 1);
  nlohmann::json value = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) {
    value = text;
    try {
      value.dump();  // the resolved section is written out (and quoted in messages)
    } catch (const nlohmann::json::type_error&) {
      throw InvalidArgument("--tuning", "the value of " + key + " is not valid UTF-8");
    }
  }
  if (!spec.tuning) spec.tuning = nlohmann::json::object();
  (*spec.tuning)[key] = value;
}

namespace {

// The multi-objective task: the verified front into `dir` (README, "Trade-offs").
int TuneParetoFront(const ProblemSpec& spec, const TuningSetup& setup, const std::string& output) {
  const std::string dir = output.empty() ? spec.name + ".pareto" : output;
  MakeOutputFolder(dir);  // fail before the search
  const InterruptGuard interrupt;
  Progress progress("candidates");
  const SpecPareto pareto = TuneSpecPareto(spec, setup, {{&interrupt.flag(), progress.Callback()}});
  const ParetoTuningResult& r = pareto.result;
  if (r.status == TuningStatus::kInterrupted) {
    std::cerr << "tsm-tune: " << r.message << "; nothing written\n";
    return kExitInterrupted;
  }
  if (r.status != TuningStatus::kOk) {
    std::cout << "Pareto tuning of " << spec.name << ": " << ToString(r.status) << "\n  "
              << r.message << "\n";
    for (const std::string& f : r.feasibility.failures) std::cout << "  infeasible: " << f << "\n";
    return r.status == TuningStatus::kAnalyticallyInfeasible ? kExitInfeasible : kExitNotFound;
  }
  WriteParetoReport(dir, *pareto.file);
  std::cout << FormatParetoSummary(*pareto.file) << "front written to " << dir << "/front.json, "
            << dir << "/front.html\n";
  return kExitOk;
}

}  // namespace

Runner AddTuneCommand(CLI::App& app) {
  struct Options {
    std::string spec, output;
    int threads = 0;
    std::optional<std::uint64_t> seed;
    std::vector<std::string> tuning;
    bool pareto = false;
  };
  auto opt = std::make_shared<Options>();
  app.add_option("spec", opt->spec, "Problem spec to tune (JSON)");
  app.add_option("-o,--output", opt->output,
                 "Gains file to write (default: ./NAME.gains.json); with --pareto, the folder "
                 "(default: ./NAME.pareto)");
  app.add_flag("--pareto", opt->pareto,
               "Multi-objective tuning of tuning.objectives: the Pareto front (also without the "
               "flag when the spec lists objectives)");
  app.add_option("--threads", opt->threads,
                 "Threads for the scenarios of a candidate (0: all cores)")
      ->check(CLI::Range(0, 256));
  app.add_option("--seed", opt->seed, "Override tuning.seed");
  app.add_option("--tuning", opt->tuning,
                 "Override a field of the spec's tuning section: KEY=VALUE (VALUE in JSON; "
                 "repeatable), e.g. --tuning global_method=cmaes");
  return [&app, opt]() {
    if (opt->spec.empty() || !app.get_subcommands().empty()) return -1;
    ProblemSpec spec = LoadSpec(opt->spec);
    for (const std::string& assignment : opt->tuning) OverrideTuning(spec, assignment);
    TuningSetup setup = MakeTuningSetup(spec, opt->threads);
    if (opt->seed) SetSeed(*opt->seed, setup);
    if (opt->pareto && !setup.pareto) {
      throw SpecError(
          spec.file, "/tuning",
          "--pareto needs \"objectives\": a list of 2 to 4 of " + JoinNames(ObjectiveNames(false)));
    }
    if (setup.pareto) return TuneParetoFront(spec, setup, opt->output);
    const std::string out = opt->output.empty() ? DefaultGainsPath(spec) : opt->output;
    CheckWritable(out);  // fail before the search, create nothing
    const InterruptGuard interrupt;
    Progress progress("candidates"), rate_progress("rates"), falsify_progress("falsification runs");
    const SpecTuning tuning = TuneSpec(spec, setup,
                                       {{&interrupt.flag(), progress.Callback()},
                                        rate_progress.Callback(),
                                        falsify_progress.Callback()});
    if (tuning.interrupted) {
      std::cerr << "tsm-tune: "
                << (tuning.result.status == TuningStatus::kInterrupted
                        ? tuning.result.message
                        : std::string("interrupted during the sample-rate sweep"))
                << "; nothing written\n";
      return kExitInterrupted;
    }
    const TuningResult& result = tuning.result;
    const TuningSetup& tuned = tuning.setup;  // with the scenarios falsification added
    const std::optional<Evaluation>& baseline = tuning.baseline;
    const GainsRates& rates = tuning.rates;
    std::cout << TuningSummary(spec, tuned, result, baseline, rates);
    if (result.status == TuningStatus::kAnalyticallyInfeasible) return kExitInfeasible;
    if (result.status != TuningStatus::kOk) return kExitNotFound;
    WriteFileAtomically(
        out,
        JsonText(GainsFileJson(spec, tuned, result, baseline, rates, tuning.falsify_rounds), 2) +
            "\n");
    std::cout << "gains written to " << out << "\n";
    return kExitOk;
  };
}

}  // namespace tsm::cli
