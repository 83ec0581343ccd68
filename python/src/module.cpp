// inertigrasp._core: the compiled half of the Python package `inertigrasp`
// (python/inertigrasp/__init__.py re-exports it). One binding file per
// library module; this file registers the exception mapping and calls them
// in dependency order.
//
// Exceptions: inertigrasp::InputError (bad user input, the first error tier of
// docs/design.md) becomes inertigrasp.InputError, a ValueError subclass with
// the same one-line message; pybind11's own errors (TypeError for bad argument
// types, ...) and Python errors raised in callbacks pass through; every other
// C++ exception becomes RuntimeError with its what().
#include "bindings.hpp"

#include <exception>

namespace inertigrasp::python {
namespace {

PyObject* input_error_type = nullptr;  // owned by the module (m.attr), never freed before it

void translate_exceptions(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const InputError& e) {
    PyErr_SetString(input_error_type, e.what());
  } catch (const py::builtin_exception&) {
    throw;  // pybind11's own mapping (type_error, value_error, ...)
  } catch (const py::error_already_set&) {
    throw;  // a Python exception, e.g. from a progress callback
  } catch (const std::bad_alloc&) {
    throw;  // MemoryError
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
}

}  // namespace
}  // namespace inertigrasp::python

PYBIND11_MODULE(_core, m) {
  namespace ip = inertigrasp::python;
  m.doc() =
      "Compiled bindings of the inertigrasp C++ library (grasp planning from inertial properties). "
      "Import the package `inertigrasp` rather than this module.";
  ip::input_error_type = PyErr_NewExceptionWithDoc(
      "inertigrasp.InputError",
      "Bad user input (a file, an option, a value): the C++ library's inertigrasp::InputError, with its "
      "one-line message naming the input and what is accepted. A subclass of ValueError.",
      PyExc_ValueError, nullptr);
  if (ip::input_error_type == nullptr) throw pybind11::error_already_set();
  m.attr("InputError") = pybind11::handle(ip::input_error_type);
  pybind11::register_exception_translator(&ip::translate_exceptions);

  ip::bind_geometry(m);
  ip::bind_wrench(m);
  ip::bind_closure(m);
  ip::bind_quality(m);
  ip::bind_planner(m);
  ip::bind_simulation(m);
}
