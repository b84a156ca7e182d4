// The two kinds of failure of core/scene/errors.hpp as the Python exceptions of vgas.errors: an
// InputError (the CLI's exit 2) as vgas.InputError with its file, key, line and problem; any other
// failure of vgas (the CLI's exit 1: RuntimeFailure, NotBuilt, an HDF5 or library error) as
// vgas.RuntimeFailure. The message is the CLI's, without its "vgas: error: " or "vgas: failed: ".
#include "core/scene/errors.hpp"
#include "python/src/bindings.hpp"

namespace vgas::python {
namespace {

// The classes live in Python (python/vgas/errors.py) so that they can also derive from ValueError
// and RuntimeError; by the time anything throws, the package has imported them.
void raise_as(const char* name, const std::string& message, const InputError* input) {
  py::object cls = py::module_::import("vgas.errors").attr(name);
  py::object error = cls(message);
  if (input) {
    error.attr("file") = input->file();
    error.attr("key") = input->key();
    error.attr("line") = input->line();
    error.attr("problem") = input->problem();
  }
  PyErr_SetObject(cls.ptr(), error.ptr());
}

}  // namespace

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_as("InputError", e.what(), &e);
    } catch (const py::error_already_set&) {
      throw;  // a Python exception on its way through C++: Python's own
    } catch (const py::builtin_exception&) {
      throw;  // pybind11's conversions (TypeError, ...)
    } catch (const std::bad_alloc&) {
      throw;  // MemoryError
    } catch (const std::exception& e) {
      raise_as("RuntimeFailure", e.what(), nullptr);
    }
  });
}

}  // namespace vgas::python
