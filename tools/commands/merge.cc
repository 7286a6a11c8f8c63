// tsm-tune merge DIR... -o OUT --spec SPEC.json [--gains G] [--compare G]... [--samples N]
//                [--seed S] [--engine E]... [--verify K] [--threads T]
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "study_options.h"
#include "tsm/common/thread_pool.h"
#include "tsm/report/robust_report.h"
#include "tsm/report/robust_summary_report.h"
#include "tsm/study/robust_merge.h"
#include "tsm/study/robust_run.h"

namespace tsm::cli {
namespace {

struct MergeCommandOptions {
  StudyOptions study;
  std::vector<std::string> dirs;
  std::string output;
  MergeOptions merge;
  int threads = 0;
};

/// ": samples 4, 17, 40", or "".
std::string Listed(const std::vector<std::uint64_t>& indices) {
  std::string text;
  for (size_t k = 0; k < indices.size(); ++k)
    text += (k ? ", " : ": samples ") + std::to_string(indices[k]);
  return text;
}

int Run(MergeCommandOptions o) {
  const RobustStudy study = DefineStudy(o.study).study;
  o.merge.threads = ThreadCount(o.threads);
  const MergeResult merged = MergeCheckpoints(study, o.dirs, o.merge);
  for (const RejectedLine& line : merged.rejected)
    std::cerr << "tsm-tune: warning: " << line.message << "; the sample was recomputed\n";
  const RobustSummary summary = WriteMergedStudy(o.output, merged);
  std::cout << "merged " << merged.content.records.size() << " samples from " << o.dirs.size()
            << " folder(s)\n"
            << merged.verified.size() << " records chosen at random (seed " << merged.verify_seed
            << ") recomputed and equal" << Listed(merged.verified) << "\n";
  if (!merged.recomputed.empty()) {
    std::cout << merged.recomputed.size() << " recomputed in place of rejected lines"
              << Listed(merged.recomputed) << "\n";
  }
  std::cout << FormatRobustSummary(summary) << "report written to "
            << (std::filesystem::path(o.output) / "report.html").string() << "\n";
  return kExitOk;
}

}  // namespace

Runner AddMergeCommand(CLI::App& app) {
  auto opt = std::make_shared<MergeCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine the output folders of robust --shard runs into one report");
  cmd->add_option("dirs", opt->dirs, "Shard output folders")->required();
  cmd->add_option("-o,--output", opt->output, "Output folder of the merged report")->required();
  cmd->add_option("--spec", opt->study.spec,
                  "The problem spec the shards ran (with the same study options)")
      ->required();
  AddStudyOptions(*cmd, opt->study);
  cmd->add_option("--verify", opt->merge.verify,
                  "Records recomputed at random and compared (default " +
                      std::to_string(kDefaultVerifiedRecords) + ")")
      ->check(CLI::Range(std::uint64_t{0}, kMaxSamples));
  cmd->add_option("--threads", opt->threads, "Worker threads for recomputation (0: all cores)")
      ->check(CLI::Range(0, 256));
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return Run(*opt);
  };
}

}  // namespace tsm::cli
