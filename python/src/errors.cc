#include "errors.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/spec_error.h"

namespace py = pybind11;

namespace tsm::python {
namespace {

// Owned for the interpreter's lifetime (never destroyed after it ends).
PyObject* error_type = nullptr;
PyObject* input_type = nullptr;
PyObject* spec_type = nullptr;
PyObject* output_type = nullptr;
PyObject* infeasible_type = nullptr;
PyObject* not_found_type = nullptr;

PyObject* AddType(py::module_& m, const char* name, const char* doc, py::tuple bases) {
  const std::string qualified = std::string("tsm_tune.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

void Raise(PyObject* type, const std::string& message, const py::dict& attributes) {
  py::object exc = py::reinterpret_borrow<py::object>(type)(message);
  for (const auto& [k, v] : attributes) exc.attr(k) = v;
  PyErr_SetObject(type, exc.ptr());
}

}  // namespace

void RegisterErrors(py::module_& m) {
  const py::handle exception(PyExc_Exception), value_error(PyExc_ValueError),
      os_error(PyExc_OSError);
  error_type = AddType(m, "Error", "Base of tsm_tune's errors.", py::make_tuple(exception));
  input_type = AddType(m, "InputError", "Bad input (the CLI's exit 2); .field names it.",
                       py::make_tuple(py::handle(error_type), value_error));
  spec_type = AddType(m, "SpecError",
                      "A bad problem spec or gains file; .file and .json_path name the value.",
                      py::make_tuple(py::handle(input_type)));
  output_type = AddType(m, "OutputError", "An output that cannot be written (exit 2).",
                        py::make_tuple(py::handle(error_type), os_error));
  infeasible_type =
      AddType(m, "InfeasibleError", "No gains of the search box meet the analytic bounds (exit 3).",
              py::make_tuple(py::handle(error_type)));
  not_found_type =
      AddType(m, "NotFoundError", "The search found no gains meeting every constraint (exit 4).",
              py::make_tuple(py::handle(error_type)));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SpecError& e) {
      py::dict a;
      a["file"] = e.file();
      a["json_path"] = e.json_path().empty() ? "/" : e.json_path();
      a["field"] = a["json_path"];
      Raise(spec_type, e.what(), a);
    } catch (const InvalidArgument& e) {
      py::dict a;
      a["field"] = e.field();
      Raise(input_type, e.what(), a);
    } catch (const OutputError& e) {
      Raise(output_type, e.what(), py::dict());
    } catch (const Infeasible& e) {
      Raise(infeasible_type, e.what(), py::dict());
    } catch (const NotFound& e) {
      Raise(not_found_type, e.what(), py::dict());
    }
  });
}

}  // namespace tsm::python
