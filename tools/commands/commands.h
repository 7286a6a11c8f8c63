#pragma once
// The tsm-tune subcommands. Each registers its options on the CLI11 app and
// returns a runner; runners throw SpecError / OutputError for bad input.
#include <CLI/CLI.hpp>
#include <functional>

namespace tsm::cli {

using Runner = std::function<int()>;

Runner AddAnalyzeCommand(CLI::App& app);
Runner AddSimulateCommand(CLI::App& app);
Runner AddRobustCommand(CLI::App& app);
Runner AddMergeCommand(CLI::App& app);
Runner AddRatesCommand(CLI::App& app);
Runner AddPickCommand(CLI::App& app);
Runner AddExportCommand(CLI::App& app);
Runner AddIdentifyCommand(CLI::App& app);
Runner AddExciteCommand(CLI::App& app);
Runner AddFalsifyCommand(CLI::App& app);
/// The main job, `tsm-tune SPEC.json`: registers its options on the app itself.
Runner AddTuneCommand(CLI::App& app);

}  // namespace tsm::cli
