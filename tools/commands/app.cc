#include "app.h"

#include <string>

#include "command_hint.h"
#include "exit_codes.h"

namespace tsm::cli {

std::unique_ptr<TsmTuneApp> BuildApp() {
  auto a = std::make_unique<TsmTuneApp>();
  CLI::App& app = a->app;
  app.set_version_flag("--version", std::string("tsm-tune ") + TSM_VERSION);
  app.require_subcommand(0, 1);
  a->runners = {AddAnalyzeCommand(app), AddSimulateCommand(app), AddRobustCommand(app),
                AddMergeCommand(app),   AddRatesCommand(app),    AddPickCommand(app),
                AddExportCommand(app),  AddIdentifyCommand(app), AddExciteCommand(app),
                AddFalsifyCommand(app), AddTuneCommand(app)};
  return a;
}

std::optional<int> ParseCommandLine(TsmTuneApp& a, int argc, const char* const* argv,
                                    std::ostream& out, std::ostream& err) {
  CLI::App& app = a.app;
  if (argc >= 2) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (const auto hint = MisspeltCommand(argv[1], names)) {
      err << "tsm-tune: error: unknown command '" << argv[1] << "'; did you mean '" << *hint
          << "'? (tsm-tune --help lists the commands)\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    app.exit(e, out, err);
    return kExitBadInput;
  }
  return std::nullopt;
}

int RunCommand(const TsmTuneApp& a, std::ostream& err) {
  for (const Runner& run : a.runners) {
    const int code = run();
    if (code >= 0) return code;
  }
  err << a.app.help();
  return kExitBadInput;
}

}  // namespace tsm::cli
