// tsm-tune robust SPEC.json [--gains G] [--compare G]... [--samples N] [--threads T]
//                 [--seed S] [-o DIR] [--shard K/N] [--replay INDEX]

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "progress.h"
#include "study_options.h"
#include "tsm/common/error.h"
#include "tsm/common/thread_pool.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/spec_error.h"
#include "tsm/report/replay_figures.h"
#include "tsm/report/replay_summary.h"
#include "tsm/report/robust_report.h"
#include "tsm/report/robust_summary_report.h"
#include "tsm/study/robust_replay.h"
#include "tsm/study/robust_run.h"

namespace tsm::cli {
namespace {

struct RobustOptions {
  StudyOptions study;
  std::string output, shard = "1/1";
  std::optional<std::uint64_t> replay;
  int threads = 0;
};

int Replay(const RobustStudy& study, const ProblemSpec& spec, std::uint64_t index,
           const std::string& dir) {
  const ReplayOutput out = ReplaySample(study, index, dir, spec.record_interval);
  RenderReplayFigures(study, index, out);
  std::cout << FormatReplay(study, index, out);
  return kExitOk;
}

int Run(const RobustOptions& o) {
  const Shard shard = ParseShard(o.shard);
  const DefinedStudy defined = DefineStudy(o.study);
  const ProblemSpec& spec = defined.spec;
  const RobustStudy& study = defined.study;
  if (o.replay && *o.replay >= study.setup.samples) {
    throw InvalidArgument("--replay", "expected a sample index in [0, " +
                                          std::to_string(study.setup.samples - 1) + "], found " +
                                          std::to_string(*o.replay));
  }
  const std::string dir = o.output.empty() ? spec.name + ".robust" : o.output;
  MakeOutputFolder(dir);
  if (o.replay) return Replay(study, spec, *o.replay, dir);

  StudyRunOptions run;
  run.threads = ThreadCount(o.threads);
  run.shard = shard;
  const InterruptGuard interrupt;
  run.stop = &interrupt.flag();
  Progress progress("samples");
  run.progress = [&progress](std::uint64_t done, std::uint64_t total) { progress(done, total); };
  const auto start = std::chrono::steady_clock::now();
  const StudyRunResult r = RunRobustStudy(study, dir, run);
  for (const RejectedLine& line : r.rejected)
    std::cerr << "tsm-tune: warning: " << line.message << "; the sample was run again\n";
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
  auto opt = std::make_shared<RobustOptions>();
  CLI::App* cmd = app.add_subcommand("robust", "Monte-Carlo robustness report of a controller");
  cmd->add_option("spec", opt->study.spec,
                  "Problem spec (JSON) with an optional robustness section")
      ->required();
  AddStudyOptions(*cmd, opt->study);
  cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 256));
  cmd->add_option("-o,--output", opt->output, "Output folder (default: ./NAME.robust)");
  cmd->add_option("--shard", opt->shard, "Run only shard K of N (samples i with i mod N = K-1)");
  cmd->add_option("--replay", opt->replay, "Run sample INDEX alone and write its trajectories");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return Run(*opt);
  };
}

}  // namespace tsm::cli
