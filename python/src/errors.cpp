// SPDX-License-Identifier: Apache-2.0
// One Python exception class per ErrorCode, all under ghpf.Error, carrying the message the CLI
// prints after "ghpf: error: ". Each also derives from the built-in exception a Python user
// would catch for that kind of failure (ValueError for bad values, OSError for files).
#include <array>
#include <new>
#include <string>

#include "bindings.hpp"
#include "ghpf/error.hpp"

namespace py = pybind11;

namespace ghpf::python {
namespace {

struct ErrorClass {
  ErrorCode code;
  const char* name;   // Python class name
  PyObject* builtin;  // extra built-in base, or nullptr
  const char* doc;
};

// Filled in bind_errors (the built-in types are only valid once Python runs).
std::array<PyObject*, 11> g_classes{};  // indexed by exit code; [0] is ghpf.Error

PyObject* new_class(py::module_& m, const char* name, const char* doc, py::tuple bases,
                    ErrorCode code) {
  py::dict attrs;
  attrs["code"] = exit_code(code);
  attrs["name"] = std::string(error_code_name(code));
  const std::string qualified = std::string("ghpf.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), attrs.ptr());
  if (cls == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(cls));  // the module keeps the reference
  return cls;
}

}  // namespace

void bind_errors(py::module_& m) {
  const ErrorClass classes[] = {
      {ErrorCode::kInternal, "InternalError", nullptr, "A bug in ghpf: an invariant failed."},
      {ErrorCode::kUsage, "UsageError", PyExc_ValueError, "An invalid option value."},
      {ErrorCode::kIo, "IoError", PyExc_OSError, "A file could not be opened, read or written."},
      {ErrorCode::kFormat, "FormatError", PyExc_ValueError, "A file or array is malformed."},
      {ErrorCode::kInvalidMap, "InvalidMapError", PyExc_ValueError,
       "Map values out of range: NaN, inf, negative or > 1, or a bad resolution/origin."},
      {ErrorCode::kInvalidProblem, "InvalidProblemError", PyExc_ValueError,
       "Start or goal outside the map, in a forbidden cell, or in the same cell."},
      {ErrorCode::kNoPath, "NoPathError", nullptr,
       "Start and goal are not connected through cells with P > 0."},
      {ErrorCode::kTooLarge, "TooLargeError", PyExc_MemoryError,
       "The grid would not fit in memory; refused before allocating."},
      {ErrorCode::kNotConverged, "NotConvergedError", nullptr,
       "The linear solver did not reach its tolerance within max_iter iterations."},
      {ErrorCode::kCancelled, "CancelledError", nullptr,
       "The solve was stopped (a Ctrl-C raises KeyboardInterrupt instead)."},
  };
  PyObject* base = PyErr_NewExceptionWithDoc(
      "ghpf.Error",
      "Base of every ghpf failure. `code` is the ghpf CLI's exit code (docs/cli.md), `name` its "
      "short name; str(e) is the message the CLI prints after 'ghpf: error: '.",
      PyExc_Exception, nullptr);
  if (base == nullptr) throw py::error_already_set();
  m.add_object("Error", py::handle(base));
  g_classes[0] = base;
  for (const ErrorClass& c : classes) {
    py::tuple bases = c.builtin != nullptr ? py::make_tuple(py::handle(base), py::handle(c.builtin))
                                           : py::make_tuple(py::handle(base));
    g_classes[static_cast<std::size_t>(exit_code(c.code))] =
        new_class(m, c.name, c.doc, bases, c.code);
  }

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      const auto k = static_cast<std::size_t>(exit_code(e.code()));
      PyErr_SetString(k < g_classes.size() && g_classes[k] != nullptr ? g_classes[k] : g_classes[0],
                      e.what());
    } catch (const std::bad_alloc&) {
      // As the CLI: running out of memory is the too-large failure.
      PyErr_SetString(g_classes[static_cast<std::size_t>(exit_code(ErrorCode::kTooLarge))],
                      "out of memory");
    }
  });
}

}  // namespace ghpf::python
