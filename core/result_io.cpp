#include "core/result_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "core/scene_io.hpp"

namespace vgas {
namespace {

// One throwing helper around HDF5 calls instead of flag checks.
hid_t check(hid_t id, const char* what) {
  if (id < 0) throw RuntimeFailure(std::string("HDF5: ") + what + " failed");
  return id;
}
void check(herr_t status, const char* what, int) {
  if (status < 0) throw RuntimeFailure(std::string("HDF5: ") + what + " failed");
}

struct Handle {  // closes an HDF5 object when it goes out of scope
  hid_t id;
  herr_t (*closer)(hid_t);
  ~Handle() {
    if (id >= 0) closer(id);
  }
};

void attr_double(hid_t obj, const std::string& name, double v) {
  Handle space{check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose};
  Handle a{check(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, H5P_DEFAULT), "H5Acreate"), H5Aclose};
  check(H5Awrite(a.id, H5T_NATIVE_DOUBLE, &v), "H5Awrite", 0);
}
void attr_string(hid_t obj, const std::string& name, const std::string& v) {
  Handle type{check(H5Tcopy(H5T_C_S1), "H5Tcopy"), H5Tclose};
  check(H5Tset_size(type.id, std::max<std::size_t>(v.size(), 1)), "H5Tset_size", 0);
  Handle space{check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose};
  Handle a{check(H5Acreate2(obj, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), "H5Acreate"), H5Aclose};
  std::string padded = v.empty() ? std::string(1, '\0') : v;
  check(H5Awrite(a.id, type.id, padded.data()), "H5Awrite", 0);
}
double read_attr_double(hid_t obj, const std::string& name) {
  Handle a{check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), ("H5Aopen " + name).c_str()), H5Aclose};
  double v;
  check(H5Aread(a.id, H5T_NATIVE_DOUBLE, &v), "H5Aread", 0);
  return v;
}
std::string read_attr_string(hid_t obj, const std::string& name) {
  Handle a{check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), ("H5Aopen " + name).c_str()), H5Aclose};
  Handle type{check(H5Aget_type(a.id), "H5Aget_type"), H5Tclose};
  const std::size_t size = H5Tget_size(type.id);
  std::string s(size, '\0');
  check(H5Aread(a.id, type.id, s.data()), "H5Aread", 0);
  const auto end = s.find('\0');
  if (end != std::string::npos) s.resize(end);
  return s;
}
bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }
bool has_link(hid_t obj, const std::string& name) { return H5Lexists(obj, name.c_str(), H5P_DEFAULT) > 0; }

void write_vector(hid_t group, const std::string& name, const std::vector<double>& v) {
  const hsize_t n = v.size();
  Handle space{check(H5Screate_simple(1, &n, nullptr), "H5Screate_simple"), H5Sclose};
  Handle d{check(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "H5Dcreate"), H5Dclose};
  if (n) check(H5Dwrite(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "H5Dwrite", 0);
}
std::vector<double> read_vector(hid_t group, const std::string& name) {
  Handle d{check(H5Dopen2(group, name.c_str(), H5P_DEFAULT), ("H5Dopen " + name).c_str()), H5Dclose};
  Handle space{check(H5Dget_space(d.id), "H5Dget_space"), H5Sclose};
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n) check(H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "H5Dread", 0);
  return v;
}
hid_t make_group(hid_t parent, const std::string& name) {
  return check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), ("H5Gcreate " + name).c_str());
}
hid_t open_group(hid_t parent, const std::string& name) {
  return check(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), ("H5Gopen " + name).c_str());
}
std::vector<std::string> children(hid_t group) {
  std::vector<std::string> names;
  H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
             [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
               static_cast<std::vector<std::string>*>(out)->push_back(name);
               return 0;
             },
             &names);
  return names;
}
std::vector<std::string> attr_names(hid_t obj) {
  std::vector<std::string> names;
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr,
              [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
                static_cast<std::vector<std::string>*>(out)->push_back(name);
                return 0;
              },
              &names);
  return names;
}

void write_estimates(hid_t parent, const std::string& name, const std::map<std::string, Estimate>& m) {
  Handle g{make_group(parent, name), H5Gclose};
  for (auto& [k, e] : m) write_vector(g.id, k, {e.value, e.stderr_});
}
std::map<std::string, Estimate> read_estimates(hid_t parent, const std::string& name) {
  std::map<std::string, Estimate> m;
  if (!has_link(parent, name)) return m;
  Handle g{open_group(parent, name), H5Gclose};
  for (auto& k : children(g.id)) {
    auto v = read_vector(g.id, k);
    if (v.size() == 2) m[k] = Estimate{v[0], v[1]};
  }
  return m;
}

// Flatten the scene's parsed values into attributes "section.key" of a group.
void write_scene_attrs(hid_t g, const nlohmann::json& j, const std::string& prefix) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) write_scene_attrs(g, *it, key);
    else if (it->is_number()) attr_double(g, key, it->get<double>());
    else if (it->is_boolean()) attr_double(g, key, it->get<bool>() ? 1.0 : 0.0);
    else if (it->is_string()) attr_string(g, key, it->get<std::string>());
  }
}

}  // namespace

void write_result(hid_t group, const Result& r) {
  attr_string(group, "level", r.level);
  attr_string(group, "version", VGAS_VERSION);
  attr_double(group, "complete", r.complete ? 1.0 : 0.0);
  {
    Handle g{make_group(group, "scene"), H5Gclose};
    attr_string(g.id, "toml", r.scene.source_text);
    attr_string(g.id, "source_file", r.scene.source_file);
    std::string overrides;
    for (auto& o : r.scene.overrides) overrides += o + "\n";
    attr_string(g.id, "overrides", overrides);
    write_scene_attrs(g.id, scene_to_json(r.scene), "");
  }
  write_estimates(group, "observables", r.observables);
  write_estimates(group, "power", r.power);
  {
    Handle g{make_group(group, "diagnostics"), H5Gclose};
    for (auto& [k, v] : r.diagnostics) attr_double(g.id, k, v);
  }
  {
    Handle g{make_group(group, "messages"), H5Gclose};
    for (auto& [k, v] : r.messages) attr_string(g.id, k, v);
  }
  {
    Handle g{make_group(group, "cost"), H5Gclose};
    attr_double(g.id, "wall_s", r.cost.wall_s);
    attr_double(g.id, "events", static_cast<double>(r.cost.events));
    attr_double(g.id, "steps", static_cast<double>(r.cost.steps));
  }
  if (!r.profiles.empty()) {
    Handle g{make_group(group, "profiles"), H5Gclose};
    for (std::size_t i = 0; i < r.profiles.size(); ++i) {
      const ProfileSet& p = r.profiles[i];
      Handle pg{make_group(g.id, std::to_string(i)), H5Gclose};
      attr_double(pg.id, "phase_lo", p.phase_lo);
      attr_double(pg.id, "phase_hi", p.phase_hi);
      write_vector(pg.id, "z", p.z);
      for (auto& [k, v] : p.field) write_vector(pg.id, k, v);
      for (auto& [k, v] : p.field_stderr) write_vector(pg.id, k + "_stderr", v);
    }
  }
  if (!r.snapshots.empty()) {
    Handle g{make_group(group, "snapshots"), H5Gclose};
    for (std::size_t i = 0; i < r.snapshots.size(); ++i) {
      const Snapshot& s = r.snapshots[i];
      Handle sg{make_group(g.id, std::to_string(i)), H5Gclose};
      attr_double(sg.id, "time", s.time);
      attr_double(sg.id, "phase", s.phase);
      attr_double(sg.id, "piston_z", s.piston_z);
      write_vector(sg.id, "x", s.x);
      write_vector(sg.id, "z", s.z);
    }
  }
  if (!r.time_series.t.empty()) {
    Handle g{make_group(group, "time_series"), H5Gclose};
    write_vector(g.id, "t", r.time_series.t);
    for (auto& [k, v] : r.time_series.value) write_vector(g.id, k, v);
  }
}

Result read_result(hid_t group) {
  Result r;
  r.level = read_attr_string(group, "level");
  r.complete = read_attr_double(group, "complete") != 0.0;
  {
    Handle g{open_group(group, "scene"), H5Gclose};
    const std::string text = read_attr_string(g.id, "toml");
    const std::string source = read_attr_string(g.id, "source_file");
    std::vector<std::string> overrides;
    if (has_attr(g.id, "overrides")) {
      std::stringstream lines(read_attr_string(g.id, "overrides"));
      for (std::string line; std::getline(lines, line);)
        if (!line.empty()) overrides.push_back(line);
    }
    r.scene = parse_scene(text, source, overrides);
  }
  r.observables = read_estimates(group, "observables");
  r.power = read_estimates(group, "power");
  if (has_link(group, "diagnostics")) {
    Handle g{open_group(group, "diagnostics"), H5Gclose};
    for (auto& k : attr_names(g.id)) r.diagnostics[k] = read_attr_double(g.id, k);
  }
  if (has_link(group, "messages")) {
    Handle g{open_group(group, "messages"), H5Gclose};
    for (auto& k : attr_names(g.id)) r.messages[k] = read_attr_string(g.id, k);
  }
  {
    Handle g{open_group(group, "cost"), H5Gclose};
    r.cost.wall_s = read_attr_double(g.id, "wall_s");
    r.cost.events = static_cast<long long>(read_attr_double(g.id, "events"));
    r.cost.steps = static_cast<long long>(read_attr_double(g.id, "steps"));
  }
  if (has_link(group, "profiles")) {
    Handle g{open_group(group, "profiles"), H5Gclose};
    const auto names = children(g.id);
    r.profiles.resize(names.size());
    for (auto& name : names) {
      const std::size_t i = std::stoul(name);
      if (i >= r.profiles.size()) continue;
      Handle pg{open_group(g.id, name), H5Gclose};
      ProfileSet& p = r.profiles[i];
      p.phase_lo = read_attr_double(pg.id, "phase_lo");
      p.phase_hi = read_attr_double(pg.id, "phase_hi");
      for (auto& f : children(pg.id)) {
        if (f == "z") p.z = read_vector(pg.id, f);
        else if (f.size() > 7 && f.substr(f.size() - 7) == "_stderr") p.field_stderr[f.substr(0, f.size() - 7)] = read_vector(pg.id, f);
        else p.field[f] = read_vector(pg.id, f);
      }
    }
  }
  if (has_link(group, "snapshots")) {
    Handle g{open_group(group, "snapshots"), H5Gclose};
    const auto names = children(g.id);
    r.snapshots.resize(names.size());
    for (auto& name : names) {
      const std::size_t i = std::stoul(name);
      if (i >= r.snapshots.size()) continue;
      Handle sg{open_group(g.id, name), H5Gclose};
      Snapshot& s = r.snapshots[i];
      s.time = read_attr_double(sg.id, "time");
      s.phase = read_attr_double(sg.id, "phase");
      s.piston_z = read_attr_double(sg.id, "piston_z");
      s.x = read_vector(sg.id, "x");
      s.z = read_vector(sg.id, "z");
    }
  }
  if (has_link(group, "time_series")) {
    Handle g{open_group(group, "time_series"), H5Gclose};
    for (auto& k : children(g.id)) {
      if (k == "t") r.time_series.t = read_vector(g.id, k);
      else r.time_series.value[k] = read_vector(g.id, k);
    }
  }
  return r;
}

void write_result_file(const std::string& path, const Result& result) {
  const std::string tmp = path + ".tmp";
  try {
    Handle f{check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), ("H5Fcreate " + tmp).c_str()), H5Fclose};
    write_result(f.id, result);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);  // a failed write leaves no partial file behind
    throw;
  }
  std::filesystem::rename(tmp, path);
}

Result read_result_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "no such result file");
  Handle f{check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), ("H5Fopen " + path).c_str()), H5Fclose};
  return read_result(f.id);
}

nlohmann::json result_to_json(const Result& r) {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  auto est = [&](const std::map<std::string, Estimate>& m) {
    json o = json::object();
    for (auto& [k, e] : m) o[k] = {{"value", num(e.value)}, {"stderr", num(e.stderr_)}};
    return o;
  };
  json j;
  j["level"] = r.level;
  j["version"] = VGAS_VERSION;
  j["scene"] = scene_to_json(r.scene);
  j["observables"] = est(r.observables);
  j["power"] = est(r.power);
  json diag = json::object();
  for (auto& [k, v] : r.diagnostics) diag[k] = num(v);
  j["diagnostics"] = diag;
  j["messages"] = r.messages;
  j["cost"] = {{"wall_s", r.cost.wall_s}, {"events", r.cost.events}, {"steps", r.cost.steps}};
  j["complete"] = r.complete;
  if (!r.profiles.empty()) {
    json ps = json::array();
    for (auto& p : r.profiles) {
      json o = {{"phase_lo", p.phase_lo}, {"phase_hi", p.phase_hi}, {"z", p.z}};
      for (auto& [k, v] : p.field) {
        json a = json::array();
        for (double x : v) a.push_back(num(x));
        o[k] = a;
      }
      ps.push_back(o);
    }
    j["profiles"] = ps;
  }
  return j;
}

void write_text_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw RuntimeFailure("cannot write " + tmp);
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw RuntimeFailure("cannot write " + tmp);
    }
  }
  std::filesystem::rename(tmp, path);
}

void write_json_file(const std::string& path, const nlohmann::json& j) { write_text_file_atomic(path, j.dump(2) + "\n"); }

}  // namespace vgas
