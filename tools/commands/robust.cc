// tsm-tune robust SPEC.json [--gains G] [--compare G]... [--samples N] [--threads T]
//                 [--seed S] [-o DIR] [--shard K/N] [--replay INDEX]

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.h"
#include "exit_codes.h"
#include "progress.h"
#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/replay_figures.h"
#include "tsm/report/replay_summary.h"
#include "tsm/report/robust_report.h"
#include "tsm/report/robust_summary.h"
#include "tsm/spec/engine_spec.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/spec_error.h"
#include "tsm/study/robust_replay.h"
#include "tsm/study/robust_run.h"

namespace tsm::cli {
namespace {

struct Options {
  std::string spec, gains, output, shard = "1/1";
  std::vector<std::string> compare, engines;
  std::optional<std::uint64_t> samples, seed, replay;
  int threads = 0;
};

/// "dir/NAME.gains.json" → "NAME".
std::string Stem(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string();
  const std::string suffix = ".gains";
  if (stem.size() > suffix.size() &&
      stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
    stem.resize(stem.size() - suffix.size());
  }
  return stem;
}

/// The spec's controller (or --gains), then every --compare gains file.
std::vector<ControllerChoice> Controllers(const ProblemSpec& spec, const Options& o) {
  std::vector<ControllerChoice> out;
  out.push_back({o.gains.empty() ? "spec" : Stem(o.gains), spec});
  if (!o.gains.empty()) ApplyGainsFile(o.gains, out.back().spec);
  for (const std::string& path : o.compare) {
    out.push_back({Stem(path), spec});
    ApplyGainsFile(path, out.back().spec);
    for (size_t i = 0; i + 1 < out.size(); ++i) {
      if (out[i].label == out.back().label)
        out.back().label += " (" + std::to_string(out.size()) + ")";
    }
  }
  return out;
}

int Replay(const RobustStudy& study, const ProblemSpec& spec, std::uint64_t index,
           const std::string& dir) {
  const ReplayOutput out = ReplaySample(study, index, dir, spec.record_interval);
  RenderReplayFigures(study, index, out);
  std::cout << FormatReplay(study, index, out);
  return kExitOk;
}

int Run(const Options& o) {
  const ProblemSpec spec = LoadProblemSpec(o.spec);
  RobustnessSetup setup = MakeRobustnessSetup(spec);
  if (o.samples) {
    setup.samples = *o.samples;
    setup.resolved["samples"] = *o.samples;
  }
  if (o.seed) {
    setup.seed = *o.seed;
    setup.resolved["seed"] = *o.seed;
  }
  if (!o.engines.empty()) {
    setup.engines = o.engines;
    setup.resolved["engines"] = o.engines;
  }
  const Shard shard = ParseShard(o.shard);
  const RobustStudy study = MakeRobustStudy(Controllers(spec, o), setup);
  if (o.replay && *o.replay >= setup.samples) {
    throw InvalidArgument("--replay", "expected a sample index in [0, " +
                                          std::to_string(setup.samples - 1) + "], found " +
                                          std::to_string(*o.replay));
  }
  const std::string dir = o.output.empty() ? spec.name + ".robust" : o.output;
  MakeOutputFolder(dir);
  if (o.replay) return Replay(study, spec, *o.replay, dir);

  StudyRunOptions run;
  run.threads = o.threads > 0 ? o.threads
                              : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  run.shard = shard;
  const InterruptGuard interrupt;
  run.stop = &interrupt.flag();
  Progress progress("samples");
  run.progress = [&progress](std::uint64_t done, std::uint64_t total) { progress(done, total); };
  const auto start = std::chrono::steady_clock::now();
  const StudyRunResult r = RunRobustStudy(study, dir, run);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "ran " << r.ran << " samples in " << seconds << " s on " << run.threads
            << " thread(s)" << (r.resumed ? ", resumed after " + std::to_string(r.resumed) : "")
            << (shard.n > 1 ? ", shard " + shard.ToString() : "") << "\n";
  if (!r.complete) {
    std::cerr << "tsm-tune: interrupted; the finished samples are in " << CheckpointPath(dir)
              << "; run the same command again to resume\n";
    return kExitInterrupted;
  }
  const RobustSummary summary = WriteRobustReport(dir, r.content, shard);
  std::cout << FormatRobustSummary(summary) << "report written to "
            << (std::filesystem::path(dir) / "report.html").string() << "\n";
  return kExitOk;
}

}  // namespace

Runner AddRobustCommand(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("robust", "Monte-Carlo robustness report of a controller");
  cmd->add_option("spec", opt->spec, "Problem spec (JSON) with an optional robustness section")
      ->required();
  cmd->add_option("--gains", opt->gains, "Gains file to study (default: the spec's controller)");
  cmd->add_option("--compare", opt->compare,
                  "Further gains files run on the same samples (repeatable)");
  cmd->add_option("--samples", opt->samples, "Number of samples (overrides robustness.samples)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100000000}));
  cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--seed", opt->seed, "Override robustness.seed")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1} << 53));
  cmd->add_option("-o,--output", opt->output, "Output folder (default: ./NAME.robust)");
  cmd->add_option("--engine", opt->engines,
                  "Plant engine(s) every variant runs on (overrides robustness.engines)")
      ->check(CLI::IsMember(EngineNames()));
  cmd->add_option("--shard", opt->shard, "Run only shard K of N (samples i with i mod N = K-1)");
  cmd->add_option("--replay", opt->replay, "Run sample INDEX alone and write its trajectories");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return Run(*opt);
  };
}

}  // namespace tsm::cli
