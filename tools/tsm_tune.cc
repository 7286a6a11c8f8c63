// tsm-tune: design, tune and verify finite-time TSM controllers.
#include <iostream>

#include "commands/app.h"
#include "commands/exit_codes.h"
#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/spec_error.h"

namespace {

int Run(int argc, char** argv) {
  using namespace tsm::cli;
  const std::unique_ptr<TsmTuneApp> app = BuildApp();
  if (const std::optional<int> code = ParseCommandLine(*app, argc, argv, std::cout, std::cerr))
    return *code;
  return RunCommand(*app, std::cerr);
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
