// vgas._vgas.levels: the level registry (compare/levels.hpp) as values: each level's name,
// description, scene section and flags, and its knobs on a scene (core/run/accuracy_knob.hpp).
#include "compare/levels.hpp"
#include "core/run/accuracy_knob.hpp"
#include "python/src/bindings.hpp"

namespace vgas::python {
namespace {

py::list levels() {
  py::list out;
  for (const auto& l : compare::registered_levels()) {
    py::dict d;
    d["name"] = l.name;
    d["description"] = l.description;
    d["section"] = l.scene_section.name;
    d["stochastic"] = l.stochastic;
    d["continues_along_scan"] = l.continues_along_scan;
    d["exact_dynamics"] = l.exact_dynamics;
    out.append(d);
  }
  return out;
}

py::list knobs(const std::string& level, const Scene& scene) {
  py::list out;
  const LevelDescriptor& l = compare::level_named(level);
  if (!l.accuracy_knobs) return out;
  for (const Knob& k : l.accuracy_knobs(scene)) {
    py::dict d;
    d["key"] = k.key;
    d["values"] = k.values;
    d["scene_value"] = k.scene_value;
    d["kind"] = std::string(kind_name(k.kind));
    d["order"] = k.order ? py::object(py::float_(*k.order)) : py::object(py::none());
    d["held"] = k.held;
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_levels(py::module_& m) {
  m.def("levels", &levels);
  m.def("knobs", &knobs, py::arg("level"), py::arg("scene"));
}

}  // namespace vgas::python
