#include "core/io/result_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/io/hdf5_util.hpp"
#include "core/io/output_file.hpp"
#include "core/io/scene_io.hpp"
#include "core/run/balance.hpp"
#include "core/scene/errors.hpp"

namespace vgas {
namespace {

// The HDF5 calls go through core/io/hdf5_util (one checked wrapper for every call).
using h5::attr_names;
using h5::children;
using h5::has_attr;
using h5::read_attr_double;
using h5::read_attr_string;
using h5::read_vector;
using h5::write_vector;
void attr_double(hid_t obj, const std::string& name, double v) { h5::write_attr(obj, name, v); }
void attr_string(hid_t obj, const std::string& name, const std::string& v) { h5::write_attr(obj, name, v); }
bool has_link(hid_t obj, const std::string& name) { return h5::exists(obj, name); }

void write_estimates(hid_t parent, const std::string& name, const std::map<std::string, Estimate>& m) {
  auto g = h5::create_group(parent, name);
  for (auto& [k, e] : m) write_vector(g.id(), k, {e.value, e.stderr_});
}
std::map<std::string, Estimate> read_estimates(hid_t parent, const std::string& name) {
  std::map<std::string, Estimate> m;
  if (!has_link(parent, name)) return m;
  auto g = h5::open_group(parent, name);
  for (auto& k : children(g.id())) {
    auto v = read_vector(g.id(), k);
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

// Snapshots (and movie frames) as /<name>/<k>/{x, z} with attrs time, phase, piston_z; nothing
// when there are none.
void write_snapshots(hid_t parent, const std::string& name, const std::vector<Snapshot>& list) {
  if (list.empty()) return;
  auto g = h5::create_group(parent, name);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Snapshot& s = list[i];
    auto sg = h5::create_group(g.id(), std::to_string(i));
    attr_double(sg.id(), "time", s.time);
    attr_double(sg.id(), "phase", s.phase);
    attr_double(sg.id(), "piston_z", s.piston_z);
    write_vector(sg.id(), "x", s.x);
    write_vector(sg.id(), "z", s.z);
  }
}
std::vector<Snapshot> read_snapshots(hid_t parent, const std::string& name) {
  std::vector<Snapshot> list;
  if (!has_link(parent, name)) return list;
  auto g = h5::open_group(parent, name);
  const auto names = children(g.id());
  list.resize(names.size());
  for (auto& key : names) {
    const std::size_t i = std::stoul(key);
    if (i >= list.size()) continue;
    auto sg = h5::open_group(g.id(), key);
    Snapshot& s = list[i];
    s.time = read_attr_double(sg.id(), "time");
    s.phase = read_attr_double(sg.id(), "phase");
    s.piston_z = read_attr_double(sg.id(), "piston_z");
    s.x = read_vector(sg.id(), "x");
    s.z = read_vector(sg.id(), "z");
  }
  return list;
}

// The closure test's raw sums as /closure (grid attributes, impact_speed_edges) with one group per
// set /closure/<k> (phase_lo, phase_hi; time per block; each sum block-major, docs/hdf5-layout.md).
void write_closure(hid_t parent, const ClosureData& c) {
  auto g = h5::create_group(parent, "closure");
  attr_double(g.id(), "z_lo", c.z_lo);
  attr_double(g.id(), "z_hi", c.z_hi);
  attr_double(g.id(), "bins", c.bins);
  attr_double(g.id(), "width", c.width);
  attr_double(g.id(), "mass", c.mass);
  attr_double(g.id(), "diameter", c.diameter);
  attr_double(g.id(), "g", c.g);
  attr_double(g.id(), "near_piston_width", c.near_piston_width);
  attr_double(g.id(), "near_piston_bins", c.near_piston_bins);
  write_vector(g.id(), "impact_speed_edges", c.impact_speed_edges);
  for (std::size_t i = 0; i < c.sets.size(); ++i) {
    const ClosureSet& s = c.sets[i];
    auto sg = h5::create_group(g.id(), std::to_string(i));
    attr_double(sg.id(), "phase_lo", s.phase_lo);
    attr_double(sg.id(), "phase_hi", s.phase_hi);
    write_vector(sg.id(), "time", s.time);
    for (auto& [k, v] : s.sums) write_vector(sg.id(), k, v);
  }
}
ClosureData read_closure(hid_t parent) {
  ClosureData c;
  auto g = h5::open_group(parent, "closure");
  c.z_lo = read_attr_double(g.id(), "z_lo");
  c.z_hi = read_attr_double(g.id(), "z_hi");
  c.bins = static_cast<int>(read_attr_double(g.id(), "bins"));
  c.width = read_attr_double(g.id(), "width");
  c.mass = read_attr_double(g.id(), "mass");
  c.diameter = read_attr_double(g.id(), "diameter");
  c.g = read_attr_double(g.id(), "g");
  c.near_piston_width = read_attr_double(g.id(), "near_piston_width");
  c.near_piston_bins = static_cast<int>(read_attr_double(g.id(), "near_piston_bins"));
  c.impact_speed_edges = read_vector(g.id(), "impact_speed_edges");
  std::size_t sets = 0;
  for (auto& name : children(g.id()))
    if (name != "impact_speed_edges") ++sets;
  c.sets.resize(sets);
  for (auto& name : children(g.id())) {
    if (name == "impact_speed_edges") continue;
    const std::size_t i = std::stoul(name);
    if (i >= c.sets.size()) continue;
    auto sg = h5::open_group(g.id(), name);
    ClosureSet& s = c.sets[i];
    s.phase_lo = read_attr_double(sg.id(), "phase_lo");
    s.phase_hi = read_attr_double(sg.id(), "phase_hi");
    for (auto& f : children(sg.id())) {
      if (f == "time") s.time = read_vector(sg.id(), f);
      else s.sums[f] = read_vector(sg.id(), f);
    }
  }
  return c;
}

}  // namespace

void write_result(hid_t group, const Result& r) {
  attr_string(group, "level", r.level);
  attr_string(group, "version", VGAS_VERSION);
  attr_double(group, "complete", r.complete ? 1.0 : 0.0);
  {
    auto g = h5::create_group(group, "scene");
    attr_string(g.id(), "toml", r.scene.source_text);
    attr_string(g.id(), "source_file", r.scene.source_file);
    std::string overrides;
    for (auto& o : r.scene.overrides) overrides += o + "\n";
    attr_string(g.id(), "overrides", overrides);
    write_scene_attrs(g.id(), scene_to_json(r.scene), "");
  }
  write_estimates(group, "observables", r.observables);
  write_estimates(group, "power", r.power);
  {
    auto g = h5::create_group(group, "diagnostics");
    for (auto& [k, v] : r.diagnostics) attr_double(g.id(), k, v);
  }
  {
    auto g = h5::create_group(group, "messages");
    for (auto& [k, v] : r.messages) attr_string(g.id(), k, v);
  }
  {
    auto g = h5::create_group(group, "cost");
    attr_double(g.id(), "wall_s", r.cost.wall_s);
    attr_double(g.id(), "events", static_cast<double>(r.cost.events));
    attr_double(g.id(), "steps", static_cast<double>(r.cost.steps));
  }
  if (!r.profiles.empty()) {
    auto g = h5::create_group(group, "profiles");
    for (std::size_t i = 0; i < r.profiles.size(); ++i) {
      const ProfileSet& p = r.profiles[i];
      auto pg = h5::create_group(g.id(), std::to_string(i));
      attr_double(pg.id(), "phase_lo", p.phase_lo);
      attr_double(pg.id(), "phase_hi", p.phase_hi);
      write_vector(pg.id(), "z", p.z);
      for (auto& [k, v] : p.field) write_vector(pg.id(), k, v);
      for (auto& [k, v] : p.field_stderr) write_vector(pg.id(), k + "_stderr", v);
    }
  }
  if (!r.closure.empty()) write_closure(group, r.closure);
  write_snapshots(group, "snapshots", r.snapshots);
  write_snapshots(group, "movie", r.movie);
  if (!r.time_series.t.empty()) {
    auto g = h5::create_group(group, "time_series");
    write_vector(g.id(), "t", r.time_series.t);
    for (auto& [k, v] : r.time_series.value) write_vector(g.id(), k, v);
  }
}

Result read_result(hid_t group, const SceneSections& levels) {
  Result r;
  r.level = read_attr_string(group, "level");
  r.complete = read_attr_double(group, "complete") != 0.0;
  {
    auto g = h5::open_group(group, "scene");
    const std::string text = read_attr_string(g.id(), "toml");
    const std::string source = read_attr_string(g.id(), "source_file");
    std::vector<std::string> overrides;
    if (has_attr(g.id(), "overrides")) {
      std::stringstream lines(read_attr_string(g.id(), "overrides"));
      for (std::string line; std::getline(lines, line);)
        if (!line.empty()) overrides.push_back(line);
    }
    r.scene = parse_scene(text, source, overrides, levels);
  }
  r.observables = read_estimates(group, "observables");
  r.power = read_estimates(group, "power");
  if (has_link(group, "diagnostics")) {
    auto g = h5::open_group(group, "diagnostics");
    for (auto& k : attr_names(g.id())) r.diagnostics[k] = read_attr_double(g.id(), k);
  }
  if (has_link(group, "messages")) {
    auto g = h5::open_group(group, "messages");
    for (auto& k : attr_names(g.id())) r.messages[k] = read_attr_string(g.id(), k);
  }
  {
    auto g = h5::open_group(group, "cost");
    r.cost.wall_s = read_attr_double(g.id(), "wall_s");
    r.cost.events = static_cast<long long>(read_attr_double(g.id(), "events"));
    r.cost.steps = static_cast<long long>(read_attr_double(g.id(), "steps"));
  }
  if (has_link(group, "profiles")) {
    auto g = h5::open_group(group, "profiles");
    const auto names = children(g.id());
    r.profiles.resize(names.size());
    for (auto& name : names) {
      const std::size_t i = std::stoul(name);
      if (i >= r.profiles.size()) continue;
      auto pg = h5::open_group(g.id(), name);
      ProfileSet& p = r.profiles[i];
      p.phase_lo = read_attr_double(pg.id(), "phase_lo");
      p.phase_hi = read_attr_double(pg.id(), "phase_hi");
      for (auto& f : children(pg.id())) {
        if (f == "z") p.z = read_vector(pg.id(), f);
        else if (f.size() > 7 && f.substr(f.size() - 7) == "_stderr") p.field_stderr[f.substr(0, f.size() - 7)] = read_vector(pg.id(), f);
        else p.field[f] = read_vector(pg.id(), f);
      }
    }
  }
  if (has_link(group, "closure")) r.closure = read_closure(group);
  r.snapshots = read_snapshots(group, "snapshots");
  r.movie = read_snapshots(group, "movie");
  if (has_link(group, "time_series")) {
    auto g = h5::open_group(group, "time_series");
    for (auto& k : children(g.id())) {
      if (k == "t") r.time_series.t = read_vector(g.id(), k);
      else r.time_series.value[k] = read_vector(g.id(), k);
    }
  }
  // The balances are a function of the stored averages: recomputed, a file written before their
  // one formulation reads as if written today (a file of today reads back unchanged).
  recompute_stored_balances(r);
  return r;
}

void write_result_file(const std::string& path, const Result& result) {
  h5::write_file_atomic(path, [&](hid_t file) { write_result(file, result); });
}

Result read_result_file(const std::string& path, const SceneSections& levels) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "no such result file");
  auto f = h5::open_file_readonly(path);
  // A scan, a comparison or another program's HDF5 file is bad input, not a runtime failure.
  if (!h5::has_attr(f.id(), "level") || !h5::exists(f.id(), "scene"))
    throw InputError(path, "", std::string("is not a vgas run result") +
                                   (h5::has_attr(f.id(), "kind") ? " (it is a vgas " + h5::read_attr_string(f.id(), "kind") + " file)" : "") +
                                   "; allowed: a file written by vgas run --out");
  return read_result(f.id(), levels);
}

std::string output_file_kind(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return "";
  if (!std::filesystem::is_regular_file(path, ec)) return "other";
  if (std::filesystem::file_size(path, ec) == 0) return "";  // an empty file holds nothing to lose
  try {
    auto f = h5::open_file_readonly(path);
    if (h5::has_attr(f.id(), "kind")) return h5::read_attr_string(f.id(), "kind");
    if (h5::has_attr(f.id(), "level")) return "run";
    return "hdf5";
  } catch (const std::exception&) {
    return "other";
  }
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
  AtomicOutput out(path);
  out.write(text);
  out.commit();
}

void write_json_file(const std::string& path, const nlohmann::json& j) { write_text_file_atomic(path, j.dump(2) + "\n"); }

}  // namespace vgas
