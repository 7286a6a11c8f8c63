// tsm_tune.tune: `tsm-tune SPEC.json` returning the gains file as a Gains.
#include "bindings.h"
#include "errors.h"
#include "interruptible.h"
#include "spec_bindings.h"
#include "tsm/common/error.h"
#include "tsm/json/spec_error.h"
#include "tsm/report/tuning_report.h"
#include "tsm/study/spec_tuning.h"

namespace py = pybind11;

namespace tsm::python {
namespace {

PyGains TuneBinding(const ProblemSpec& spec, std::optional<std::uint64_t> seed,
                    std::optional<int> threads, const py::object& progress) {
  TuningSetup setup = MakeTuningSetup(spec, ThreadsArgument(threads));
  if (seed) SetSeed(*seed, setup);
  if (setup.pareto) {
    throw SpecError(spec.file, "/tuning/objectives",
                    "tune() runs the single-objective task; for the Pareto front call "
                    "pareto(spec)");
  }
  Interruptible call(progress);
  const SpecTuning t = call.Run([&] {
    return TuneSpec(spec, setup,
                    {{&call.stop(), call.IntProgress("candidates")},
                     call.IntProgress("rates"),
                     call.IntProgress("falsification runs")});
  });
  if (t.interrupted) RaiseInterrupted();
  const TuningResult& r = t.result;
  if (r.status == TuningStatus::kAnalyticallyInfeasible) {
    std::string message = r.message;  // then the failing bounds, as the CLI prints them
    for (const std::string& f : r.feasibility.failures) message += "\n  infeasible: " + f;
    throw Infeasible(message);
  }
  if (r.status != TuningStatus::kOk) throw NotFound(r.message);
  return PyGains{{GainsFileJson(spec, t.setup, r, t.baseline, t.rates, t.falsify_rounds),
                  spec.name + ".gains.json"}};
}

}  // namespace

void RegisterTune(py::module_& m) {
  m.def("tune", &TuneBinding, py::arg("spec"), py::arg("seed") = py::none(),
        py::arg("threads") = py::none(), py::arg("progress") = py::none(),
        "Tunes the spec (its tuning section) as `tsm-tune SPEC.json` does and returns the gains "
        "file. Raises InfeasibleError (exit 3) or NotFoundError (exit 4); `progress(done, total, "
        "unit)` is called on this thread; Ctrl-C stops the search (KeyboardInterrupt).");
}

}  // namespace tsm::python
