// The Python module tsm_tune: a thin layer over the library (README,
// "Python API"). Every function has the CLI command's validation, results
// and numbers; nothing is computed here.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "errors.h"

PYBIND11_MODULE(tsm_tune, m) {
  m.doc() = "tsm-tune: design, tune and verify finite-time terminal-sliding-mode controllers";
  m.attr("__version__") = TSM_VERSION;
  tsm::python::RegisterErrors(m);
  tsm::python::RegisterSpec(m);
  tsm::python::RegisterAnalyze(m);
  tsm::python::RegisterSimulate(m);
  tsm::python::RegisterTune(m);
  tsm::python::RegisterRobust(m);
  tsm::python::RegisterFalsify(m);
  tsm::python::RegisterRates(m);
  tsm::python::RegisterPareto(m);
  tsm::python::RegisterIdentify(m);
}
