// tsm-tune falsify SPEC.json [--gains G] [--budget N] [--seed S] [--threads T]
//                  [--family F] [--segments K] [--no-random] [--random-samples N] [-o DIR]
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "load_spec.h"
#include "progress.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/falsify_report.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/robustness_spec.h"

namespace tsm::cli {

Runner AddFalsifyCommand(CLI::App& app) {
  struct Options {
    std::string spec, gains, output, family = "piecewise_constant";
    int budget = 1000, segments = 8, threads = 0, random_samples = 0;
    std::uint64_t seed = 1;
    bool no_random = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "falsify", "Search the spec's uncertainty for the run that violates its specs most");
  cmd->add_option("spec", opt->spec, "Problem spec (JSON) with an optional robustness section")
      ->required();
  cmd->add_option("--gains", opt->gains, "Gains file to falsify (default: the spec's controller)");
  cmd->add_option("--budget", opt->budget, "Simulations of the search (default 1000)")
      ->check(CLI::Range(10, 10000000));
  cmd->add_option("--seed", opt->seed, "Seed of the search and of the random study (default 1)")
      ->check(CLI::Range(std::uint64_t{0}, kMaxSeed));
  cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--family", opt->family,
                  "Disturbance the search shapes (default piecewise_constant)")
      ->check(CLI::IsMember(FalsifyFamilyNames()));
  cmd->add_option("--segments", opt->segments,
                  "Segments per joint of piecewise_constant and bang_bang (default 8)")
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--no-random", opt->no_random,
                "Skip the random study of the same budget run beside the search");
  cmd->add_option("--random-samples", opt->random_samples,
                  "Samples of the random study beside the search (default: the budget)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("-o,--output", opt->output, "Output folder (default: ./NAME.falsify)");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    ProblemSpec spec = LoadSpec(opt->spec);
    if (!opt->gains.empty()) ApplyGainsFile(opt->gains, spec);
    const RobustnessSetup setup = MakeRobustnessSetup(spec);
    const std::string dir = opt->output.empty() ? spec.name + ".falsify" : opt->output;
    MakeOutputFolder(dir);

    FalsifyOptions o;
    o.budget = opt->budget;
    o.seed = opt->seed;
    o.family = *ParseFalsifyFamily(opt->family);
    o.segments = opt->segments;
    o.compare_random = !opt->no_random;
    o.random_samples = opt->random_samples;
    ThreadPool pool(ThreadCount(opt->threads));
    o.pool = &pool;
    const InterruptGuard interrupt;
    o.stop = &interrupt.flag();
    Progress search("evaluations"), random("random samples");
    o.progress = [&](const std::string& what, int done, int total) {
      (what == "search" ? search : random)(static_cast<std::uint64_t>(done),
                                           static_cast<std::uint64_t>(total));
    };
    const FalsifyResult r = Falsify(spec, setup, o);
    if (r.evaluations() == 0) {
      std::cerr << "tsm-tune: interrupted before the first evaluation; nothing written\n";
      return kExitInterrupted;
    }
    WriteFalsifyReport(dir, spec, r, o);
    std::cout << FormatFalsify(spec, r, o) << "written to " << dir << "/worst.json, " << dir
              << "/falsify.json and " << dir << "/report.html\n";
    if (r.interrupted) {
      std::cerr << "tsm-tune: interrupted; the best case so far is written\n";
      return kExitInterrupted;
    }
    return r.worst.margin.value < 0.0 ? kExitViolation : kExitOk;
  };
}

}  // namespace tsm::cli
