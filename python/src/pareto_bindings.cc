// tsm_tune.pareto and tsm_tune.pick: `tsm-tune SPEC.json --pareto` returning
// front.json as a dict, and `tsm-tune pick` returning a Gains.
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "bindings.h"
#include "errors.h"
#include "interruptible.h"
#include "json_object.h"
#include "spec_bindings.h"
#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/json/spec_error.h"
#include "tsm/report/pareto_report.h"
#include "tsm/sim/metric_table.h"
#include "tsm/study/pareto_pick.h"
#include "tsm/study/spec_pareto.h"
#include "tsm/study/spec_tuning.h"

namespace py = pybind11;

namespace tsm::python {
namespace {

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

py::object ParetoBinding(const ProblemSpec& spec, std::optional<std::uint64_t> seed,
                         std::optional<int> threads, const std::optional<std::string>& output,
                         const py::object& progress) {
  TuningSetup setup = MakeTuningSetup(spec, ThreadsArgument(threads));
  if (seed) SetSeed(*seed, setup);
  if (!setup.pareto) {
    throw SpecError(
        spec.file, "/tuning",
        "pareto() needs \"objectives\": a list of 2 to 4 of " + Joined(ObjectiveNames(false)));
  }
  if (output) MakeOutputFolder(*output);  // fail before the search
  Interruptible call(progress);
  const SpecPareto p = call.Run([&] {
    return TuneSpecPareto(spec, setup, {{&call.stop(), call.IntProgress("candidates")}});
  });
  const ParetoTuningResult& r = p.result;
  if (r.status == TuningStatus::kInterrupted) RaiseInterrupted();
  if (r.status == TuningStatus::kAnalyticallyInfeasible) {
    std::string message = r.message;
    for (const std::string& f : r.feasibility.failures) message += "\n  infeasible: " + f;
    throw Infeasible(message);
  }
  if (r.status != TuningStatus::kOk) throw NotFound(r.message);
  if (output) WriteParetoReport(*output, *p.file);
  return ToPython(ToJson(*p.file));
}

PyGains PickBinding(const std::string& front_dir, bool knee, std::optional<std::size_t> index,
                    const std::map<std::string, double>& max,
                    const std::optional<std::string>& output) {
  PickRule rule{knee, index, {}};
  for (const auto& [name, value] : max) {
    if (std::isnan(value))
      throw InvalidArgument("max[" + name + "]", "expected a number, found NaN");
    rule.max.emplace_back(name, value);
  }
  RequireOneChoice(knee, index.has_value(), !max.empty());
  if (output) CheckWritable(*output);
  const FrontFileRecord front = ReadFrontFile(front_dir);
  const PickedGains picked = Pick(front, rule);
  if (output) WriteFileAtomically(*output, JsonText(picked.gains_file, 2) + "\n");
  return PyGains{{picked.gains_file, front.path + ", point " + std::to_string(picked.index)}};
}

}  // namespace

void RegisterPareto(py::module_& m) {
  m.def("pareto", &ParetoBinding, py::arg("spec"), py::arg("seed") = py::none(),
        py::arg("threads") = py::none(), py::arg("output") = py::none(),
        py::arg("progress") = py::none(),
        "The Pareto front of `tsm-tune SPEC.json --pareto` (the spec's tuning.objectives) as a "
        "dict (front.json). With `output`, front.json, front.svg and front.html are written "
        "there. Raises InfeasibleError (exit 3) or NotFoundError (exit 4); Ctrl-C stops the "
        "search (KeyboardInterrupt).");
  m.def("pick", &PickBinding, py::arg("front"), py::arg("knee") = false,
        py::arg("index") = py::none(), py::arg("max") = std::map<std::string, double>{},
        py::arg("output") = py::none(),
        "One point of a Pareto front folder (`tsm-tune pick`) as a Gains: exactly one of "
        "`knee=True`, `index=I` or `max={objective: limit, ...}` (among the points within every "
        "limit, the best in the first objective). With `output`, the gains file is written.");
}

}  // namespace tsm::python
