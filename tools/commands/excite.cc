// tsm-tune excite EXC.json -o DIR [--seed S] [--json]
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "exit_codes.h"
#include "progress.h"
#include "tsm/identify/excitation.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/report/excitation_report.h"
#include "tsm/spec/excitation_spec.h"

namespace tsm::cli {
namespace {

struct ExciteOptions {
  std::string spec, output;
  std::optional<std::uint64_t> seed;
  bool json = false;
};

int Run(const ExciteOptions& o) {
  ExcitationSpec spec = LoadExcitationSpec(o.spec);
  if (o.seed) SetExcitationSeed(spec, *o.seed);
  for (const std::string& w : spec.warnings) std::cerr << "tsm-tune: warning: " << w << "\n";
  MakeOutputFolder(o.output);  // fail before the search

  ExcitationOptions options = spec.options;
  const InterruptGuard interrupt;
  Progress progress("evaluations");
  options.stop = &interrupt.flag();
  options.progress = progress.Callback();
  const ExcitationResult result =
      DesignExcitation(spec.urdf->rigid_body_chain(), spec.limits, options);
  if (result.interrupted) {
    std::cerr << "tsm-tune: interrupted; nothing written\n";
    return kExitInterrupted;
  }
  WriteExcitationReport(o.output, spec, result);
  if (o.json) {
    std::cout << JsonText(ExcitationJson(spec, result), 2) << "\n";
  } else {
    std::cout << FormatExcitationSummary(spec, result) << "written to " << o.output
              << ": excitation.csv, excitation.json, reference.json\n";
  }
  return kExitOk;
}

}  // namespace

Runner AddExciteCommand(CLI::App& app) {
  auto opt = std::make_shared<ExciteOptions>();
  CLI::App* cmd = app.add_subcommand(
      "excite", "Design a periodic excitation trajectory (Fourier series) for identification");
  cmd->add_option("spec", opt->spec, "Excitation spec (JSON)")->required();
  cmd->add_option("-o,--output", opt->output,
                  "Write excitation.csv, excitation.json and reference.json here")
      ->required();
  cmd->add_option("--seed", opt->seed, "Override the spec's seed");
  cmd->add_flag("--json", opt->json, "Print excitation.json instead of a summary");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return Run(*opt);
  };
}

}  // namespace tsm::cli
