// tsm-tune export GAINS.json --format yaml|json|cpp [-o FILE] [--spec SPEC.json]
//                [--name NAME]
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "exit_codes.h"
#include "load_spec.h"
#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/gains_export.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/problem_spec.h"

namespace tsm::cli {
namespace {

struct ExportOptions {
  std::string gains, format, output, spec, name;
};

int Run(const ExportOptions& o) {
  if (!o.output.empty()) CheckWritable(o.output);
  std::optional<ProblemSpec> spec;
  if (!o.spec.empty()) spec = LoadSpec(o.spec);
  const std::string text =
      ExportGains(LoadGainsDocument(o.gains), o.format, spec ? &*spec : nullptr, o.name, "--name");
  if (o.output.empty()) {
    std::cout << text;
  } else {
    WriteFileAtomically(o.output, text);
    std::cout << o.format << " of " << o.gains << " written to " << o.output << "\n";
  }
  return kExitOk;
}

}  // namespace

Runner AddExportCommand(CLI::App& app) {
  auto opt = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Write a gains file as a ros2_control YAML, a flat JSON or a C++ header");
  cmd->add_option("gains", opt->gains, "Gains file (from tsm-tune SPEC.json or pick)")->required();
  cmd->add_option("--format", opt->format, "yaml | json | cpp")
      ->required()
      ->check(CLI::IsMember({"yaml", "json", "cpp"}));
  cmd->add_option("-o,--output", opt->output, "File to write (default: standard output)");
  cmd->add_option("--spec", opt->spec,
                  "Problem spec: joint names from its URDF (default joint1 ... jointN)");
  cmd->add_option("--name", opt->name,
                  "Controller name (yaml; default tsm_controller) or namespace (cpp; default the "
                  "spec's name)");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return Run(*opt);
  };
}

}  // namespace tsm::cli
