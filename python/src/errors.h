#pragma once
// The module's exceptions (README, "Python API"): the CLI's exit codes as
// Python exception classes, and the translation of the library's errors.
//   Error                 base of all below
//   InputError(ValueError)  bad input, exit 2; .field
//   SpecError(InputError)   bad spec or gains file; .file, .json_path
//   OutputError(OSError)    cannot write; exit 2
//   InfeasibleError         exit 3: no gains of the box meet the analytic bounds
//   NotFoundError           exit 4: the search found no gains meeting every spec
#include <pybind11/pybind11.h>

#include <stdexcept>

namespace tsm::python {

/// Thrown by the bindings; translated to InfeasibleError / NotFoundError.
struct Infeasible : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct NotFound : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Adds the exception classes to `m` and registers the translator.
void RegisterErrors(pybind11::module_& m);

}  // namespace tsm::python
