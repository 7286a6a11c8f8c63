// tsm-tune identify ID.json -o DIR [--json]
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "progress.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/report/identification_report.h"
#include "tsm/spec/identification_spec.h"
#include "tsm/study/identification_study.h"

namespace tsm::cli {
namespace {

struct IdentifyOptions {
  std::string spec, output;
  bool json = false;
};

int Run(const IdentifyOptions& o) {
  const IdentificationSpec spec = LoadIdentificationSpec(o.spec);
  for (const std::string& w : spec.warnings) std::cerr << "tsm-tune: warning: " << w << "\n";
  MakeOutputFolder(o.output);  // fail before the work
  const InterruptGuard interrupt;
  const IdentificationStudy study = RunIdentification(
      spec, [](const std::string& step) { std::cerr << "identify: " << step << "\n"; },
      &interrupt.flag());
  if (study.interrupted || interrupt.flag().load()) {
    std::cerr << "tsm-tune: interrupted; nothing written\n";
    return kExitInterrupted;
  }
  WriteIdentificationReport(o.output, spec, study);
  if (o.json) {
    std::cout << JsonText(IdentificationJson(spec, study), 2) << "\n";
  } else {
    std::cout << FormatIdentificationSummary(study) << "written to " << o.output
              << ": identified.urdf, identification.json, disturbance.json\n";
  }
  return kExitOk;
}

}  // namespace

Runner AddIdentifyCommand(CLI::App& app) {
  auto opt = std::make_shared<IdentifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "identify", "Identify the model, friction and disturbance bound from robot logs");
  cmd->add_option("spec", opt->spec, "Identification spec (JSON)")->required();
  cmd->add_option("-o,--output", opt->output,
                  "Write identified.urdf, identification.json and disturbance.json here")
      ->required();
  cmd->add_flag("--json", opt->json, "Print identification.json instead of a summary");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return Run(*opt);
  };
}

}  // namespace tsm::cli
