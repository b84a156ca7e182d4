// vgas._vgas.compare: the levels side by side on one scene, as `vgas compare` runs them
// (compare/level_comparison.hpp, compare/phase_comparison.hpp), its file the CLI's compare.h5.
#include "compare/interrupt.hpp"
#include "compare/level_comparison.hpp"
#include "compare/levels.hpp"
#include "compare/phase_comparison.hpp"
#include "core/scene/errors.hpp"
#include "python/src/bindings.hpp"

namespace vgas::python {
namespace {

py::dict phases(const compare::LevelComparison& c) {
  const compare::PhaseComparison p = compare::compare_phases(c);
  py::dict out, z_cm, distance;
  out["phase"] = array_of(p.phase);
  for (const auto& [level, v] : p.z_cm) z_cm[py::str(level)] = array_of(v);
  for (const auto& [level, v] : p.n_distance) distance[py::str(level)] = array_of(v);
  out["z_cm"] = z_cm;
  out["thermal_T_bed"] = p.thermal_T_bed;
  out["n_distance"] = distance;
  return out;
}

py::tuple compare_levels(const Scene& scene, const std::string& levels, int threads, bool progress) {
  const auto names = compare::parse_level_list(levels);
  if (threads < 1) throw InputError("vgas.compare", "threads", "is " + std::to_string(threads) + "; allowed: threads >= 1");
  compare::LevelComparison c;
  const bool interrupted = run_interruptibly([&](const std::function<bool()>& cancelled) {
    c = compare::compare_levels(scene, names, threads, !progress, cancelled);
  });
  if (interrupted)
    for (auto& [level, r] : c.results) compare::flag_interrupted(r);
  return py::make_tuple(std::move(c), interrupted);
}

}  // namespace

void bind_compare(py::module_& m) {
  py::class_<compare::LevelComparison>(m, "Comparison")
      .def_static("load", &compare::read_comparison_file, py::arg("path"))
      .def("save", [](const compare::LevelComparison& c, const std::string& path) { compare::write_comparison_file(c, path); },
           py::arg("path"))
      .def_property_readonly("scene", [](const compare::LevelComparison& c) { return c.scene; })
      .def_property_readonly("reference", [](const compare::LevelComparison& c) { return c.reference; })
      .def_property_readonly("results", [](const compare::LevelComparison& c) { return c.results; })
      .def_property_readonly("failures", [](const compare::LevelComparison& c) { return c.failures; })
      .def_property_readonly("profile_distance", [](const compare::LevelComparison& c) { return c.profile_distance; })
      .def("phases", &phases)
      .def("markdown", [](const compare::LevelComparison& c) {
        return compare::comparison_markdown(c) + compare::phase_markdown(compare::compare_phases(c), c);
      });
  m.def("compare", &compare_levels, py::arg("scene"), py::arg("levels"), py::arg("threads"), py::arg("progress") = false);
}

}  // namespace vgas::python
