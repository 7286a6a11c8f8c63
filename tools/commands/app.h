#pragma once
// The tsm-tune command line: the CLI11 app with every command, its parse and
// its dispatch, apart from main() so that the command-line fuzz harness
// (tests/fuzz/) can parse argument lists without running a command.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

#include "commands.h"

namespace tsm::cli {

struct TsmTuneApp {
  CLI::App app{"tsm-tune: design, tune and verify finite-time terminal-sliding-mode controllers"};
  std::vector<Runner> runners;  ///< one per command; the first that takes the parse runs
};

/// The app with every command registered (the runners keep pointers into it:
/// it does not move).
std::unique_ptr<TsmTuneApp> BuildApp();

/// Parses argv into the commands' options. The exit code when the parse ends
/// the run: 0 for --help and --version (printed to `out`), kExitBadInput for
/// a misspelt command or a CLI11 parse error (message on `err`); nothing
/// when a command is to run.
std::optional<int> ParseCommandLine(TsmTuneApp& app, int argc, const char* const* argv,
                                    std::ostream& out, std::ostream& err);

/// Runs the parsed command; the help and kExitBadInput when no command takes it.
int RunCommand(const TsmTuneApp& app, std::ostream& err);

}  // namespace tsm::cli
