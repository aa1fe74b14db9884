#include "JsonBridge.hpp"

#include "phongdiff/core/InputError.hpp"

namespace py = pybind11;

namespace phongdiff::python {

py::object toPython(const nlohmann::json& j) {
  // Non-finite figures are null in the libraries' JSON already; dump() cannot fail here.
  return py::module_::import("json").attr("loads")(j.dump());
}

nlohmann::json fromPython(const py::handle& o, const std::string& what) {
  std::string text;
  try {
    text = py::module_::import("json")
               .attr("dumps")(o, py::arg("allow_nan") = false)
               .cast<std::string>();
  } catch (const py::error_already_set& e) {
    throw core::InputError(what +
                           ": expected JSON values (dict, list, str, finite numbers, "
                           "bool, None): " +
                           std::string(e.what()).substr(0, 200));
  }
  return nlohmann::json::parse(text);
}

}  // namespace phongdiff::python
