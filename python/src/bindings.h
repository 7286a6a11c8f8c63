#pragma once
// The parts of the module, each registered by one function (module.cc).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // in every part: one set of type casters

namespace tsm::python {

void RegisterSpec(pybind11::module_& m);      ///< Spec, Gains
void RegisterAnalyze(pybind11::module_& m);   ///< analyze
void RegisterSimulate(pybind11::module_& m);  ///< simulate, Result
void RegisterTune(pybind11::module_& m);      ///< tune
void RegisterRobust(pybind11::module_& m);    ///< robust, Study
void RegisterFalsify(pybind11::module_& m);   ///< falsify, Falsification
void RegisterRates(pybind11::module_& m);     ///< rates
void RegisterPareto(pybind11::module_& m);    ///< pareto, pick
void RegisterIdentify(pybind11::module_& m);  ///< identify, excite

}  // namespace tsm::python
