// tsm_tune.identify and excite: `tsm-tune identify` and `excite`, with the
// JSON they write returned.
#include <optional>
#include <string>

#include "bindings.h"
#include "interruptible.h"
#include "json_object.h"
#include "spec_bindings.h"
#include "tsm/identify/excitation.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/excitation_report.h"
#include "tsm/report/identification_report.h"
#include "tsm/spec/excitation_spec.h"
#include "tsm/spec/identification_spec.h"
#include "tsm/study/identification_study.h"

namespace py = pybind11;

namespace tsm::python {
namespace {

void Warn(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1);
}

py::object IdentifyBinding(const std::string& spec_path, const std::string& output) {
  const IdentificationSpec spec = LoadIdentificationSpec(spec_path);
  Warn(spec.warnings);
  MakeOutputFolder(output);  // fail before the work
  Interruptible call{py::none()};
  const IdentificationStudy study =
      call.Run([&] { return RunIdentification(spec, {}, &call.stop()); });
  if (study.interrupted) RaiseInterrupted();
  WriteIdentificationReport(output, spec, study);
  return ToPython(IdentificationJson(spec, study));
}

py::object ExciteBinding(const std::string& spec_path, const std::string& output,
                         std::optional<std::uint64_t> seed, const py::object& progress) {
  ExcitationSpec spec = LoadExcitationSpec(spec_path);
  if (seed) SetExcitationSeed(spec, *seed);
  Warn(spec.warnings);
  MakeOutputFolder(output);  // fail before the search
  ExcitationOptions options = spec.options;
  Interruptible call(progress);
  options.stop = &call.stop();
  options.progress = call.IntProgress("evaluations");
  const ExcitationResult result = call.Run(
      [&] { return DesignExcitation(spec.urdf->rigid_body_chain(), spec.limits, options); });
  if (result.interrupted) RaiseInterrupted();
  WriteExcitationReport(output, spec, result);
  return ToPython(ExcitationJson(spec, result));
}

}  // namespace

void RegisterIdentify(py::module_& m) {
  m.def(
      "identify", &IdentifyBinding, py::arg("spec"), py::arg("output"),
      "`tsm-tune identify`: the model, friction and disturbance bound from the robot logs an "
      "identification spec (a JSON file's path) names. Writes identified.urdf, "
      "identification.json and disturbance.json into `output` and returns "
      "identification.json as a dict. Warnings about the logs are Python warnings; Ctrl-C stops it "
      "(KeyboardInterrupt).");
  m.def("excite", &ExciteBinding, py::arg("spec"), py::arg("output"), py::arg("seed") = py::none(),
        py::arg("progress") = py::none(),
        "`tsm-tune excite`: a periodic excitation trajectory for identification from an "
        "excitation spec (a JSON file's path). Writes excitation.csv, excitation.json and "
        "reference.json into `output` and returns excitation.json as a dict. Ctrl-C stops the "
        "search (KeyboardInterrupt).");
}

}  // namespace tsm::python
