// tsm-tune merge DIR... -o OUT
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/robust_report.h"
#include "tsm/report/robust_summary.h"
#include "tsm/study/robust_merge.h"
#include "tsm/study/robust_run.h"

namespace tsm::cli {

Runner AddMergeCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> dirs;
    std::string output;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine the output folders of robust --shard runs into one report");
  cmd->add_option("dirs", opt->dirs, "Shard output folders")->required();
  cmd->add_option("-o,--output", opt->output, "Output folder of the merged report")->required();
  return [cmd, opt]() {
    if (!*cmd) return -1;
    const CheckpointContent merged = MergeCheckpoints(opt->dirs);
    MakeOutputFolder(opt->output);
    WriteFileAtomically(CheckpointPath(opt->output), CheckpointText(merged));
    const RobustSummary summary = WriteRobustReport(opt->output, merged, Shard{});
    std::cout << "merged " << merged.records.size() << " samples from " << opt->dirs.size()
              << " folder(s)\n"
              << FormatRobustSummary(summary) << "report written to "
              << (std::filesystem::path(opt->output) / "report.html").string() << "\n";
    return kExitOk;
  };
}

}  // namespace tsm::cli
