#include "json_object.h"

#include <cmath>
#include <string>

#include "tsm/common/error.h"

namespace py = pybind11;

namespace tsm::python {

py::object ToPython(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const nlohmann::json& v : value) out.append(ToPython(v));
      return std::move(out);
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : value.items()) out[py::str(k)] = ToPython(v);
      return std::move(out);
    }
    case nlohmann::json::value_t::binary:
      break;
  }
  throw InvalidArgument("json", "a binary value has no Python form");
}

nlohmann::json FromPython(const py::handle& value, const std::string& where) {
  const std::string at = where.empty() ? "/" : where;
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "tolist")) return FromPython(value.attr("tolist")(), where);  // NumPy
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__")) {
    const py::int_ i(py::reinterpret_borrow<py::object>(value));
    if (i < py::int_(0)) return i.cast<std::int64_t>();
    return i.cast<std::uint64_t>();
  }
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__")) {
    const double x = value.cast<double>();
    if (!std::isfinite(x))
      throw InvalidArgument(at, "expected a finite number, found " + FormatValue(x));
    return x;
  }
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw InvalidArgument(at, "expected string keys, found " + py::repr(k).cast<std::string>());
      const std::string key = k.cast<std::string>();
      out[key] = FromPython(v, where + "/" + key);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    int i = 0;
    for (const py::handle& v : value)
      out.push_back(FromPython(v, where + "/" + std::to_string(i++)));
    return out;
  }
  throw InvalidArgument(at,
                        "expected a JSON value (dict, list, str, number, bool or None), found " +
                            py::repr(value).cast<std::string>());
}

}  // namespace tsm::python
