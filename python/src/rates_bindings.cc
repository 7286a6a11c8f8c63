// tsm_tune.rates: `tsm-tune rates`, the sweep's JSON (rates.json) as a dict.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "interruptible.h"
#include "json_object.h"
#include "spec_bindings.h"
#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/rate_report.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/study/spec_rates.h"

namespace py = pybind11;

namespace tsm::python {
namespace {

py::object RatesBinding(const ProblemSpec& spec, const py::object& gains,
                        const std::optional<std::vector<double>>& rates, bool certificate,
                        std::optional<int> threads, const std::optional<std::string>& output,
                        const py::object& progress) {
  ProblemSpec s = spec;
  std::string source = "spec";
  if (const std::optional<GainsDocument> g = GainsOf(gains)) {
    ApplyGains(*g, s);
    source = g->source;
  }
  SpecRatesOptions o;
  if (rates) {
    for (size_t i = 0; i < rates->size(); ++i) {
      const double r = (*rates)[i];
      if (!(r > 0.0 && r < 1e7))
        throw InvalidArgument("rates[" + std::to_string(i) + "]",
                              "expected a sample rate in (0, 1e7) Hz, found " + FormatValue(r));
    }
    o.rates_hz = *rates;
  }
  o.certify = certificate;
  o.threads = ThreadsArgument(threads);
  Interruptible call(progress);
  o.stop = &call.stop();
  o.progress = call.IntProgress("rates");
  const SpecRates sweep_of(s, source, o);
  if (output) MakeOutputFolder(*output);
  const RateSweep sweep = call.Run([&] { return sweep_of.Run(); });
  if (sweep.interrupted) RaiseInterrupted();
  if (output) WriteRateReport(*output, sweep_of.context(), sweep);
  return ToPython(ToJson(sweep_of.context(), sweep));
}

}  // namespace

void RegisterRates(py::module_& m) {
  m.def("rates", &RatesBinding, py::arg("spec"), py::arg("gains") = py::none(),
        py::arg("rates") = py::none(), py::arg("certificate") = true,
        py::arg("threads") = py::none(), py::arg("output") = py::none(),
        py::arg("progress") = py::none(),
        "The sample-rate sweep of `tsm-tune rates` as a dict (rates.json): the lowest rate "
        "meeting every spec and the lowest certified one. `certificate=False` simulates only. "
        "With `output`, rates.json, rates.svg and rates.html are written there. Ctrl-C stops it "
        "(KeyboardInterrupt).");
}

}  // namespace tsm::python
