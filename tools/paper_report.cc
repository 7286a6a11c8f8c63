// tsm-paper-report: regenerates reports/yu2005/ (the paper's Section 5).
#include "tsm/report/paper_report.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "commands/exit_codes.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/spec_error.h"

int main(int argc, char** argv) {
  CLI::App app{"Regenerates the reproduction report of Yu et al. (2005), Section 5"};
  std::string problems = "problems", out = "reports/yu2005";
  app.add_option("--problems", problems, "Folder with yu2005_fig{1,2,3,4}.json")
      ->capture_default_str();
  app.add_option("-o,--output", out, "Output folder")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : tsm::cli::kExitBadInput;
  }
  try {
    const auto figs = tsm::LoadPaperProblems(problems);
    tsm::MakeOutputFolder(out);  // before the runs: a bad folder fails at once
    tsm::WritePaperReport(tsm::RunPaperStudy(figs), out);
    std::cout << "wrote " << out << "/README.md\n";
    return tsm::cli::kExitOk;
  } catch (const tsm::SpecError& e) {
    std::cerr << "tsm-paper-report: error: " << e.what() << "\n";
    return tsm::cli::kExitBadInput;
  } catch (const tsm::OutputError& e) {
    std::cerr << "tsm-paper-report: error: " << e.what() << "\n";
    return tsm::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "tsm-paper-report: internal error: " << e.what() << "\n";
    return tsm::cli::kExitInternal;
  }
}
