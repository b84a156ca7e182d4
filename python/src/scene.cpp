// vgas._vgas.Scene: a core Scene read through the CLI's own loader (core/io/scene_io.hpp) with the
// registered levels' sections, so a scene from Python is validated as `vgas check` validates it
// and its errors are the CLI's. A dict or a --set value from Python is written as TOML by toml++
// and read back by that loader: there is no second reader.
#include <toml++/toml.h>

#include <optional>
#include <sstream>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/run/memory_estimate.hpp"
#include "core/scene/errors.hpp"
#include "python/src/bindings.hpp"

namespace vgas::python {
namespace {

// The source name of a scene given as text or as a dict (where a file's path would be).
constexpr const char* dict_source = "<dict>";

toml::table table_of(py::handle dict, const std::string& key, const std::string& source);
toml::array array_of_values(py::handle sequence, const std::string& key, const std::string& source);

// A Python value as a TOML value handed to `sink` (a toml::value's content, a table or an array);
// `key` names it in the error (an InputError, as for a bad scene value). Tables and arrays recurse
// through the two functions above, so only a few sinks are ever instantiated.
template <class Sink>
void emit_toml(py::handle value, const std::string& key, const std::string& source, Sink&& sink) {
  if (py::isinstance<py::bool_>(value)) return sink(value.cast<bool>());
  if (py::isinstance<py::int_>(value)) return sink(value.cast<int64_t>());
  if (py::isinstance<py::float_>(value)) return sink(value.cast<double>());
  if (py::isinstance<py::str>(value)) return sink(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) return sink(table_of(value, key, source));
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) return sink(array_of_values(value, key, source));
  // NumPy scalars and other numbers: an integer stays one, anything else with __float__ is a float.
  if (py::hasattr(value, "__index__")) return sink(value.cast<int64_t>());
  if (py::hasattr(value, "__float__")) return sink(value.cast<double>());
  throw InputError(source, key,
                   "is a " + std::string(py::str(py::type::of(value).attr("__name__"))) +
                       "; allowed: a bool, int, float, str, list or dict (a TOML value)");
}

toml::table table_of(py::handle dict, const std::string& key, const std::string& source) {
  toml::table table;
  for (auto [k, v] : dict.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) throw InputError(source, key, "has a key that is not a string; allowed: a dict of str keys");
    const std::string name = k.cast<std::string>();
    emit_toml(v, key.empty() ? name : key + "." + name, source, [&](auto&& x) { table.insert(name, std::move(x)); });
  }
  return table;
}

toml::array array_of_values(py::handle sequence, const std::string& key, const std::string& source) {
  toml::array array;
  for (auto item : sequence) emit_toml(item, key, source, [&](auto&& x) { array.push_back(std::move(x)); });
  return array;
}

void set_inline(toml::node& node) {
  if (auto* t = node.as_table()) {
    t->is_inline(true);
    for (auto&& [k, v] : *t) set_inline(v);
  } else if (auto* a = node.as_array()) {
    for (auto& v : *a) set_inline(v);
  }
}

std::string toml_text(const toml::table& table) {
  std::ostringstream out;
  out << toml::toml_formatter{table};
  return out.str();
}

// A Python value as the VALUE of a --set KEY=VALUE (TOML; tables inline).
std::string toml_value_text(py::handle value, const std::string& key) {
  toml::table holder;
  emit_toml(value, key, "--set", [&](auto&& x) { holder.insert("v", std::move(x)); });
  set_inline(*holder.get("v"));
  std::string text = toml_text(holder);  // "v = VALUE"
  const auto eq = text.find('=');
  text = text.substr(eq + 1);
  const auto a = text.find_first_not_of(" \n"), b = text.find_last_not_of(" \n");
  return a == std::string::npos ? std::string() : text.substr(a, b - a + 1);
}

Scene from_dict(const py::dict& d, const std::vector<std::string>& overrides) {
  return parse_scene(toml_text(table_of(d, "", dict_source)), dict_source, overrides, compare::scene_sections());
}

// What `vgas check` prints and refuses, as values: the derived quantities, each level's memory
// estimate; the same refusals (memory, a law a level is not compiled for) as InputError.
py::dict check(const Scene& scene) {
  py::dict out = python_of(scene_to_json(scene)["derived"]);
  py::dict memory;
  std::optional<InputError> refused;
  for (const auto& level : compare::registered_levels()) {
    memory[py::str(level.name)] = level.estimate_memory(scene).bytes();
    try {
      level.refuse_if_too_large(scene, physical_memory_bytes());
    } catch (const InputError& e) {
      if (!refused) refused = e;
    }
  }
  if (refused) throw *refused;
  for (const auto& level : compare::registered_levels())
    if (level.refuse_unusable_laws) level.refuse_unusable_laws(scene);
  out["memory_bytes"] = memory;
  return out;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<Scene>(m, "Scene")
      .def_static("default", [](const std::vector<std::string>& overrides) { return default_scene(overrides, compare::scene_sections()); },
                  py::arg("overrides") = std::vector<std::string>{})
      .def_static("from_file", [](const std::string& path, const std::vector<std::string>& overrides) {
            return load_scene(path, overrides, compare::scene_sections());
          }, py::arg("path"), py::arg("overrides") = std::vector<std::string>{})
      .def_static("from_toml", [](const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
            return parse_scene(text, source, overrides, compare::scene_sections());
          }, py::arg("text"), py::arg("source") = "<string>", py::arg("overrides") = std::vector<std::string>{})
      .def_static("from_dict", &from_dict, py::arg("values"), py::arg("overrides") = std::vector<std::string>{})
      .def_static("toml_value", &toml_value_text, py::arg("value"), py::arg("key") = "")
      // The scene with one more --set KEY=VALUE: read again from its text, as the CLI reads it.
      .def("with_override", [](const Scene& s, const std::string& assignment) {
            std::vector<std::string> overrides = s.overrides;
            overrides.push_back(assignment);
            return parse_scene(s.source_text, s.source_file, overrides, compare::scene_sections());
          })
      .def_property_readonly("source_file", [](const Scene& s) { return s.source_file; })
      .def_property_readonly("source_text", [](const Scene& s) { return s.source_text; })
      .def_property_readonly("overrides", [](const Scene& s) { return s.overrides; })
      .def("values", [](const Scene& s) { return python_of(scene_to_json(s)); })
      .def("describe", [](const Scene& s) { return describe_scene(s, compare::scene_sections()); })
      .def("check", &check);
}

}  // namespace vgas::python
