// The Pareto front reader: the input as DIR/front.json, read by `tsm-tune
// pick DIR -o OUT` run end to end with --knee, --index 0 and --max.
// Property: pick rejects the front (exit code 2, with a message) or writes a
// gains file that the gains reader (`--gains`, `export`) accepts.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands/app.h"
#include "commands/exit_codes.h"
#include "fuzz_support.h"
#include "tsm/spec/gains_spec.h"

namespace {

namespace fs = std::filesystem;

void Pick(const std::vector<std::string>& choice) {
  using namespace tsm;
  const std::string out = (tsm::fuzz::ScratchDir() / "picked.gains.json").string();
  fs::remove(out);
  std::vector<std::string> words = {"tsm-tune", "pick", tsm::fuzz::ScratchDir().string(), "-o",
                                    out};
  words.insert(words.end(), choice.begin(), choice.end());
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  const std::unique_ptr<cli::TsmTuneApp> app = cli::BuildApp();
  std::ostringstream text, err;
  fuzz::Require(!cli::ParseCommandLine(*app, static_cast<int>(argv.size()), argv.data(), text, err),
                "pick's own command line refused: " + err.str());
  int code = cli::kExitBadInput;
  std::streambuf* const cout = std::cout.rdbuf(text.rdbuf());  // "point I of ... written to"
  const bool read = fuzz::ReadOrReject([&] { code = cli::RunCommand(*app, err); });
  std::cout.rdbuf(cout);
  if (!read) {
    fuzz::Require(!fs::exists(out), "a rejected pick left " + out);
    return;
  }
  fuzz::Require(code == cli::kExitOk, "pick ended with exit code " + std::to_string(code));
  try {
    ReadGainsFile(out);
  } catch (const SpecError& e) {
    fuzz::Violated(std::string("pick wrote a gains file the gains reader refuses: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::ofstream(tsm::fuzz::ScratchDir() / "front.json", std::ios::binary)
      << tsm::fuzz::Text(data, size);
  Pick({"--knee"});
  Pick({"--index", "0"});
  Pick({"--max", "peak_torque=1e300"});
  return 0;
}
