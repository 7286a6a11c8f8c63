// tsm_tune.analyze: `tsm-tune analyze --json` as a dict.
#include "bindings.h"
#include "json_object.h"
#include "spec_bindings.h"
#include "tsm/report/analysis_report.h"
#include "tsm/study/spec_analysis.h"

namespace py = pybind11;

namespace tsm::python {

void RegisterAnalyze(py::module_& m) {
  m.def(
      "analyze",
      [](const ProblemSpec& spec, const py::object& gains, bool entry) {
        const ProblemSpec s = WithGains(spec, gains);
        return ToPython(ToJson(s, AnalyzeSpec(s, entry)));
      },
      py::arg("spec"), py::arg("gains") = py::none(), py::arg("entry") = true,
      "The analytic bounds per joint (eqs. 29-42): the dict `tsm-tune analyze --json` prints.");
}

}  // namespace tsm::python
