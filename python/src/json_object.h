#pragma once
// JSON values of the library (nlohmann::json) as Python objects and back:
// objects ↔ dict, arrays ↔ list, numbers ↔ int/float (the same double), so
// a dict from the module equals the CLI's JSON parsed by Python's json.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace tsm::python {

pybind11::object ToPython(const nlohmann::json& value);
/// Throws tsm::InvalidArgument naming `where` (a JSON path) for a value JSON
/// cannot hold (a non-string key, a NaN, an object of another type).
nlohmann::json FromPython(const pybind11::handle& value, const std::string& where = "");

}  // namespace tsm::python
