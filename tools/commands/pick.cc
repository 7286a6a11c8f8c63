// tsm-tune pick DIR (--knee | --index I | --max NAME=VALUE...) -o GAINS.json
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/study/pareto_pick.h"

namespace tsm::cli {
namespace {

struct PickOptions {
  std::string dir, output;
  bool knee = false;
  std::optional<std::size_t> index;
  std::vector<std::string> max;
};

int Run(const PickOptions& o) {
  RequireOneChoice(o.knee, o.index.has_value(), !o.max.empty());
  CheckWritable(o.output);
  const FrontFileRecord front = ReadFrontFile(o.dir);
  const PickedGains picked = Pick(front, {o.knee, o.index, ParseLimits(o.max, front.objectives)});
  WriteFileAtomically(o.output, JsonText(picked.gains_file, 2) + "\n");
  std::cout << "point " << picked.index << " of " << front.path << " written to " << o.output
            << "\n";
  return kExitOk;
}

}  // namespace

Runner AddPickCommand(CLI::App& app) {
  auto opt = std::make_shared<PickOptions>();
  CLI::App* cmd =
      app.add_subcommand("pick", "Write one point of a Pareto front as an ordinary gains file");
  cmd->add_option("dir", opt->dir, "Folder of tsm-tune SPEC.json --pareto (holds front.json)")
      ->required();
  cmd->add_flag("--knee", opt->knee, "The knee of the front");
  cmd->add_option("--index", opt->index, "Point I of front.json");
  cmd->add_option("--max", opt->max,
                  "NAME=VALUE: among the points with objective NAME <= VALUE (repeatable), the "
                  "best in the first objective");
  cmd->add_option("-o,--output", opt->output, "Gains file to write")->required();
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return Run(*opt);
  };
}

}  // namespace tsm::cli
