// _phongdiff: the C++ libraries for Python. The package phongdiff (__init__.py) wraps it
// with keyword arguments, paths and dicts; the figures all come from here.
#include <pybind11/pybind11.h>

#include "Bindings.hpp"
#include "phongdiff/core/Failure.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_phongdiff, m) {
  m.doc() = "phongdiff's C++ libraries (use the phongdiff package, not this module)";
  // The CLI's kinds of failure (core/Failure.hpp): exit 2 and 3 become these, with the
  // same one-line messages; an internal error stays a RuntimeError.
  static py::exception<void> inputError(m, "InputError", PyExc_ValueError);
  static py::exception<void> rendererUnavailable(m, "RendererUnavailable", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;
    } catch (const py::builtin_exception&) {
      throw;
    } catch (...) {
      const phongdiff::core::Failure f = phongdiff::core::currentFailure();
      const std::string text = f.option.empty() ? f.message : f.option + ": " + f.message;
      switch (f.kind) {
        case phongdiff::core::FailureKind::BadInput:
          PyErr_SetString(inputError.ptr(), text.c_str());
          return;
        case phongdiff::core::FailureKind::RendererUnavailable:
          PyErr_SetString(rendererUnavailable.ptr(), text.c_str());
          return;
        case phongdiff::core::FailureKind::Internal:
          PyErr_SetString(PyExc_RuntimeError, ("internal error: " + text).c_str());
          return;
      }
    }
  });
  m.attr("__version__") = PHONGDIFF_VERSION;
  phongdiff::python::bindScene(m);
  phongdiff::python::bindRender(m);
  phongdiff::python::bindCompare(m);
  phongdiff::python::bindDiagnose(m);
}
