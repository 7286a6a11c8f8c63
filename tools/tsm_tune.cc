// tsm-tune: design, tune and verify finite-time TSM controllers.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "commands/command_hint.h"
#include "commands/commands.h"
#include "commands/exit_codes.h"
#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/spec/spec_error.h"

namespace {

int Run(int argc, char** argv) {
  using namespace tsm::cli;
  CLI::App app{"tsm-tune: design, tune and verify finite-time terminal-sliding-mode controllers"};
  app.set_version_flag("--version", std::string("tsm-tune ") + TSM_VERSION);
  app.require_subcommand(0, 1);
  const std::vector<Runner> runners = {
      AddAnalyzeCommand(app), AddSimulateCommand(app), AddRobustCommand(app), AddMergeCommand(app),
      AddRatesCommand(app),   AddPickCommand(app),     AddTuneCommand(app)};
  if (argc >= 2) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (const auto hint = MisspeltCommand(argv[1], names)) {
      std::cerr << "tsm-tune: error: unknown command '" << argv[1] << "'; did you mean '" << *hint
                << "'? (tsm-tune --help lists the commands)\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  for (const Runner& run : runners) {
    const int code = run();
    if (code >= 0) return code;
  }
  std::cerr << app.help();
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const tsm::SpecError& e) {
    std::cerr << "tsm-tune: error: " << e.what() << "\n";
    return tsm::cli::kExitBadInput;
  } catch (const tsm::OutputError& e) {
    std::cerr << "tsm-tune: error: " << e.what() << "\n";
    return tsm::cli::kExitBadInput;
  } catch (const tsm::InvalidArgument& e) {
    std::cerr << "tsm-tune: error: " << e.what() << "\n";
    return tsm::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "tsm-tune: internal error: " << e.what() << "\n";
    return tsm::cli::kExitInternal;
  }
}
