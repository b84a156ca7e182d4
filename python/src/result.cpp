// vgas._vgas.Result: a core Result (core/run/result.hpp) as plain Python values and NumPy arrays (the
// package's vgas.Result dresses them), written and read with the CLI's own files: result.save is
// core/io/result_io's write_result_file (the file of `vgas run --out`), load its read_result_file,
// save_h5md core/io/h5md_trajectory (the file of `vgas plot --h5md`).
#include "compare/levels.hpp"
#include "core/io/h5md_trajectory.hpp"
#include "core/io/result_io.hpp"
#include "core/io/xyz_snapshot.hpp"
#include "core/run/units.hpp"
#include "python/src/bindings.hpp"

namespace vgas::python {
namespace {

py::dict estimates(const std::map<std::string, Estimate>& m) {
  py::dict out;
  for (const auto& [k, e] : m) out[py::str(k)] = py::make_tuple(e.value, e.stderr_);
  return out;
}

py::dict arrays(const std::map<std::string, std::vector<double>>& m) {
  py::dict out;
  for (const auto& [k, v] : m) out[py::str(k)] = array_of(v);
  return out;
}

py::list profiles(const Result& r) {
  py::list out;
  for (const ProfileSet& p : r.profiles) {
    py::dict d;
    d["z"] = array_of(p.z);
    d["fields"] = arrays(p.field);
    d["errors"] = arrays(p.field_stderr);
    d["phase_lo"] = p.phase_lo;
    d["phase_hi"] = p.phase_hi;
    out.append(d);
  }
  return out;
}

py::list frames(const std::vector<Snapshot>& list) {
  py::list out;
  for (const Snapshot& s : list) {
    py::dict d;
    d["time"] = s.time;
    d["phase"] = s.phase;
    d["piston_z"] = s.piston_z;
    d["x"] = array_of(s.x);
    d["z"] = array_of(s.z);
    out.append(d);
  }
  return out;
}

py::dict time_series(const Result& r) {
  py::dict out = arrays(r.time_series.value);
  if (!r.time_series.t.empty()) out["t"] = array_of(r.time_series.t);
  return out;
}

}  // namespace

py::array_t<double> array_of(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::object python_of(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = python_of(*it);
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(python_of(v));
      return l;
    }
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

void bind_result(py::module_& m) {
  py::class_<Result>(m, "Result")
      .def_static("load", [](const std::string& path) { return read_result_file(path, compare::scene_sections()); },
                  py::arg("path"))
      .def("save", [](const Result& r, const std::string& path) { write_result_file(path, r); }, py::arg("path"))
      .def("save_json", [](const Result& r, const std::string& path) { write_json_file(path, result_to_json(r)); },
           py::arg("path"))
      .def("save_h5md", [](const Result& r, const std::string& path, const std::string& author) {
            write_h5md_file(path, r, author);
          }, py::arg("path"), py::arg("author") = "")
      .def("save_xyz", [](const Result& r, const std::string& path) { write_xyz_file(path, r); }, py::arg("path"))
      .def("to_json", [](const Result& r) { return python_of(result_to_json(r)); })
      .def_property_readonly("level", [](const Result& r) { return r.level; })
      .def_property_readonly("scene", [](const Result& r) { return r.scene; })
      .def_property_readonly("complete", [](const Result& r) { return r.complete; })
      .def_property_readonly("observables", [](const Result& r) { return estimates(r.observables); })
      .def_property_readonly("power", [](const Result& r) { return estimates(r.power); })
      .def_property_readonly("profiles", &profiles)
      .def_property_readonly("snapshots", [](const Result& r) { return frames(r.snapshots); })
      .def_property_readonly("movie", [](const Result& r) { return frames(r.movie); })
      .def_property_readonly("time_series", &time_series)
      .def_property_readonly("diagnostics", [](const Result& r) { return r.diagnostics; })
      .def_property_readonly("messages", [](const Result& r) { return r.messages; })
      .def_property_readonly("cost", [](const Result& r) {
        py::dict d;
        d["wall_s"] = r.cost.wall_s;
        d["events"] = r.cost.events;
        d["steps"] = r.cost.steps;
        return d;
      });
  m.def("unit_of", &unit_of, py::arg("observable"));
  m.def("power_unit", &power_unit);
  m.def("file_kind", &output_file_kind, py::arg("path"));
}

}  // namespace vgas::python
