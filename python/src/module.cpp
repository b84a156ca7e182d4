// The extension module vgas._vgas (docs/python.md); the package python/vgas/ is its interface.
#include "python/src/bindings.hpp"

PYBIND11_MODULE(_vgas, m) {
  m.doc() = "vgas's C++ core: scenes, levels, results, scans and comparisons (use the package vgas)";
  m.attr("version") = VGAS_VERSION;
  vgas::python::bind_errors(m);
  vgas::python::bind_scene(m);
  vgas::python::bind_result(m);
  vgas::python::bind_run(m);
  vgas::python::bind_scan(m);
  vgas::python::bind_compare(m);
  vgas::python::bind_levels(m);
}
