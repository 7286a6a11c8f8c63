// tsm-tune rates SPEC.json [--gains G] [--rates 100,200,...] [--no-certificate] [-o DIR] [--json]
//   [--threads N]
#include <cstdlib>
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "load_spec.h"
#include "progress.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/report/rate_report.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/study/spec_rates.h"

namespace tsm::cli {
namespace {

struct RatesOptions {
  std::string spec, gains, output;
  std::vector<double> rates;
  int threads = 0;
  bool json = false;
  bool no_certificate = false;
};

int Run(const RatesOptions& o) {
  ProblemSpec spec = LoadSpec(o.spec);
  if (!o.gains.empty()) ApplyGainsFile(o.gains, spec);
  const InterruptGuard interrupt;
  Progress progress("rates");
  SpecRatesOptions options;
  options.rates_hz = o.rates;
  options.certify = !o.no_certificate;
  options.threads = o.threads;
  options.stop = &interrupt.flag();
  options.progress = progress.Callback();
  const SpecRates rates(spec, o.gains.empty() ? "spec" : o.gains, options);
  if (!o.output.empty()) MakeOutputFolder(o.output);  // fail before the sweep
  const RateSweep sweep = rates.Run();
  if (sweep.interrupted) {
    std::cerr << "tsm-tune: interrupted; nothing written\n";
    return kExitInterrupted;
  }
  if (!o.output.empty()) WriteRateReport(o.output, rates.context(), sweep);
  if (o.json) {
    std::cout << JsonText(ToJson(rates.context(), sweep), 2) << "\n";
  } else {
    std::cout << FormatRateTable(rates.context(), sweep);
    if (!o.output.empty()) std::cout << "report written to " << o.output << "/rates.html\n";
  }
  return kExitOk;
}

}  // namespace

Runner AddRatesCommand(CLI::App& app) {
  auto opt = std::make_shared<RatesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "rates", "Sweep the sample rate and find the lowest one meeting every spec");
  cmd->add_option("spec", opt->spec, "Problem spec (JSON); its tuning scenarios are run")
      ->required();
  cmd->add_option("--gains", opt->gains, "Gains file to study (default: the spec's controller)");
  cmd->add_option("--rates", opt->rates,
                  "Sample rates to sweep [Hz], comma-separated (default: 100 Hz to 10 kHz, five "
                  "per decade)")
      ->delimiter(',')
      ->check(CLI::Validator(
          [](std::string& text) {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !(v > 0.0 && v < 1e7)) {
              return "expected sample rates in (0, 1e7) Hz, found '" + text + "'";
            }
            return std::string();
          },
          "RATE"));
  cmd->add_option("-o,--output", opt->output, "Write rates.json, rates.svg and rates.html here");
  cmd->add_flag("--no-certificate", opt->no_certificate,
                "Simulate only: skip the certified bound at each rate (most of the run time)");
  cmd->add_flag("--json", opt->json, "Print JSON instead of a table");
  cmd->add_option("--threads", opt->threads, "Threads for the scenarios of a rate (0: all cores)")
      ->check(CLI::Range(0, 256));
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return Run(*opt);
  };
}

}  // namespace tsm::cli
