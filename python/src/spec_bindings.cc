// tsm_tune.Spec and tsm_tune.Gains.
#include "spec_bindings.h"

#include <pybind11/numpy.h>

#include <filesystem>

#include "bindings.h"
#include "json_object.h"
#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_node.h"
#include "tsm/json/json_text.h"
#include "tsm/report/gains_export.h"

namespace py = pybind11;

namespace tsm::python {
namespace {

py::array_t<double> ToArray(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

PyGains GainsFromDict(const py::dict& d, const std::string& source) {
  PyGains g{{FromPython(d), source}};
  if (!g.doc.json.is_object() || !g.doc.json.contains("gains"))
    throw SpecError(source, "/gains", "expected the gains of a gains file, found none");
  return g;
}

}  // namespace

std::optional<GainsDocument> GainsOf(const py::object& gains) {
  if (gains.is_none()) return std::nullopt;
  if (!py::isinstance<PyGains>(gains))
    throw InvalidArgument(
        "gains", "expected a tsm_tune.Gains or None, found " + py::repr(gains).cast<std::string>());
  return gains.cast<const PyGains&>().doc;
}

int ThreadsArgument(const std::optional<int>& threads) {
  const int n = threads.value_or(0);
  if (n < 0 || n > 256)
    throw InvalidArgument("threads", "expected 0 (all cores) to 256, found " + std::to_string(n));
  return n;
}

ProblemSpec WithGains(const ProblemSpec& spec, const py::object& gains) {
  ProblemSpec out = spec;
  if (const auto doc = GainsOf(gains)) ApplyGains(*doc, out);
  return out;
}

void RegisterSpec(py::module_& m) {
  py::class_<ProblemSpec>(m, "Spec", "A validated problem spec (README, \"Writing a spec\").")
      .def_static(
          "load", [](const std::string& path) { return LoadProblemSpec(path); }, py::arg("path"),
          "Reads and validates a spec file; raises SpecError naming the file and JSON path.")
      .def_static(
          "from_dict",
          [](const py::dict& d, const std::string& file) {
            return ParseProblemSpec(FromPython(d), file);
          },
          py::arg("d"), py::arg("file") = "<dict>",
          "Validates a spec given as a dict; `file` names it in messages and is the folder "
          "relative paths (a URDF) resolve against.")
      .def(
          "to_dict", [](const ProblemSpec& s) { return ToPython(s.resolved); },
          "The resolved spec: every default filled in.")
      .def_property_readonly("name", [](const ProblemSpec& s) { return s.name; })
      .def_property_readonly("file", [](const ProblemSpec& s) { return s.file; })
      .def_property_readonly("dof", [](const ProblemSpec& s) { return s.dof; })
      .def_property_readonly("law", [](const ProblemSpec& s) { return s.controller.law; })
      .def_property_readonly(
          "warnings", [](const ProblemSpec& s) { return s.warnings; },
          "What the spec's models accepted but warn of (the CLI prints them), each naming the "
          "file")
      .def("__repr__", [](const ProblemSpec& s) {
        return "<tsm_tune.Spec " + s.name + " (" + std::to_string(s.dof) + " joints, " + s.file +
               ")>";
      });

  py::class_<PyGains>(m, "Gains", "A gains file's content (tsm-tune SPEC.json writes one).")
      .def_static(
          "load", [](const std::string& path) { return PyGains{LoadGainsDocument(path)}; },
          py::arg("path"))
      .def_static("from_dict", &GainsFromDict, py::arg("d"), py::arg("source") = "<dict>")
      .def(
          "save",
          [](const PyGains& g, const std::string& path) {
            WriteFileAtomically(path, JsonText(g.doc.json, 2) + "\n");
          },
          py::arg("path"), "Writes the gains file (atomically), as the CLI writes it.")
      .def("to_dict", [](const PyGains& g) { return ToPython(g.doc.json); })
      .def(
          "export",
          [](const PyGains& g, const std::string& format, const py::object& spec,
             const std::string& name) {
            if (!spec.is_none() && !py::isinstance<ProblemSpec>(spec))
              throw InvalidArgument("spec", "expected a tsm_tune.Spec or None, found " +
                                                py::repr(spec).cast<std::string>());
            return ExportGains(g.doc, format,
                               spec.is_none() ? nullptr : &spec.cast<const ProblemSpec&>(), name);
          },
          py::arg("format"), py::arg("spec") = py::none(), py::arg("name") = "",
          "The text of `tsm-tune export GAINS --format yaml|json|cpp [--spec] [--name]`.")
      .def_property_readonly("source", [](const PyGains& g) { return g.doc.source; })
      .def_property_readonly(
          "law", [](const PyGains& g) { return g.doc.json.value("law", "continuous_tsm"); })
      .def_property_readonly(
          "values",
          [](const PyGains& g) {
            py::dict out;
            const JsonNode gains = JsonNode(g.doc.json, g.doc.source).At("gains");
            for (const auto& [name, v] : g.doc.json.at("gains").items())
              out[py::str(name)] = ToArray(gains.At(name).Numbers());
            return out;
          },
          "{name: per-joint values} as NumPy arrays.")
      .def("__repr__", [](const PyGains& g) {
        return "<tsm_tune.Gains " + g.doc.json.value("law", std::string("continuous_tsm")) +
               " from " + g.doc.source + ">";
      });
}

}  // namespace tsm::python
