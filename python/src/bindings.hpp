#pragma once
// The C++ side of the Python module (docs/python.md): `vgas._vgas`, wrapped by the package
// python/vgas/ into the classes a user sees. One file per concept: errors, scenes, results, runs,
// scans, comparisons, the level registry. No physics here: every call goes to core/ or compare/.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vgas::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_scene(py::module_& m);
void bind_result(py::module_& m);
void bind_run(py::module_& m);
void bind_scan(py::module_& m);
void bind_compare(py::module_& m);
void bind_levels(py::module_& m);

// A JSON value (scene_to_json, ...) as the Python value of the same shape.
py::object python_of(const nlohmann::json& j);
// A copy as a NumPy array (float64).
py::array_t<double> array_of(const std::vector<double>& values);

// Runs `work(cancelled)` with the GIL released. Called from the interpreter's main thread, it runs
// under the CLI's InterruptGuard (compare/interrupt.hpp): Ctrl-C or SIGTERM makes `cancelled()`
// true, the level stops at its next check, and this returns true; Python's own handlers are back
// afterwards. From another thread there is no signal to catch (Python delivers them to the main
// thread) and `cancelled` is empty.
bool run_interruptibly(const std::function<void(const std::function<bool()>& cancelled)>& work);

}  // namespace vgas::python
