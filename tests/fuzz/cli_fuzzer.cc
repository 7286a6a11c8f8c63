// The tsm-tune command line: the input's lines are the arguments after
// "tsm-tune", parsed by the CLI11 app of every command (and the misspelt-
// command hint) without running the command.
// Property: the parse ends in the documented exit codes, 0 (--help,
// --version) or 2 (a bad option or command), or leaves a command to run.
#include <sstream>

#include "commands/app.h"
#include "commands/exit_codes.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tsm;
  std::vector<std::string> words = fuzz::Lines(fuzz::Text(data, size));
  words.insert(words.begin(), "tsm-tune");
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  const std::unique_ptr<cli::TsmTuneApp> app = cli::BuildApp();
  std::ostringstream out, err;
  // No exception: the parse throws nothing that main() maps to exit code 2.
  const std::optional<int> code =
      cli::ParseCommandLine(*app, static_cast<int>(argv.size()), argv.data(), out, err);
  if (!code) return 0;
  fuzz::Require(*code == cli::kExitOk || *code == cli::kExitBadInput,
                "the parse ended with exit code " + std::to_string(*code));
  fuzz::Require(*code == cli::kExitOk || !err.str().empty(), "exit code 2 without a message");
  return 0;
}
