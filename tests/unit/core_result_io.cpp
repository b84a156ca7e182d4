// HDF5 and JSON round trips of a Result (docs/architecture.md, "Results and files"; core/io/result_io.hpp).
#include "tests/support/temp_dir.hpp"
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "tests/support/bitwise_equal.hpp"

using namespace vgas;
namespace fs = std::filesystem;

namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();

using vgas_test::TempDir;

using vgas_test::same;

Result sample_result() {
  Result r;
  r.level = "particles";
  r.scene = parse_scene("# a test scene\n[grains]\nlayers = 2\n[gravity]\ng = 9.8\n[restitution]\nlaw = \"constant\"\n"
                        "r = 0.9\n[measure]\nprofiles = { bins = 20 }\n",
                        "data/scenes/test.toml", {"piston.frequency=22", "measure.profiles.bins=8"});
  r.observables[obs::pressure] = {0.123, 0.004};
  r.observables[obs::lid_rate] = {4567.0, 89.0};
  r.observables[obs::lid_impulse] = {5.4e-6, 1e-7};
  r.observables[obs::T_total] = {3.1e-5, 2e-7};
  r.observables[obs::T_bed] = {1.7e-5, nan};  // an unknown error
  r.observables[obs::piston_force] = {0.417, 0.006};
  r.power[power::injected] = {0.012, 0.0003};
  r.power[power::dissipated] = {0.0119, 0.0002};
  r.power[power::disks] = {0.008, 0.0001};
  r.power[power::lid] = {0.002, 0.00005};
  r.power[power::piston] = {0.0019, 0.00004};
  for (int k = 0; k < 3; ++k) {
    ProfileSet p;
    p.phase_lo = k == 0 ? 0.0 : (k - 1) * 0.5;
    p.phase_hi = k == 0 ? 1.0 : k * 0.5;
    for (int b = 0; b < 8; ++b) p.z.push_back(0.001 * (b + 0.5) + k);
    for (const char* f : {"n", "T", "T_x", "T_z", "u_z"}) {
      std::vector<double> v, e;
      for (int b = 0; b < 8; ++b) v.push_back(b == 7 ? nan : 1e3 * b + k + f[0]), e.push_back(0.5 * b);
      p.field[f] = v;
      p.field_stderr[f] = e;
    }
    r.profiles.push_back(p);
  }
  for (int k = 0; k < 11; ++k) {  // more than 10, so that "10" sorts before "2"
    Snapshot s;
    s.time = 1.25 + k;
    s.phase = 0.0;
    s.piston_z = -0.0125;
    for (int i = 0; i < 5 * k; ++i) s.x.push_back(0.01 * i + k), s.z.push_back(0.002 * i);
    r.snapshots.push_back(s);
  }
  for (int i = 0; i < 50; ++i) {
    r.time_series.t.push_back(1e-3 * i);
    r.time_series.value["T_total"].push_back(1e-5 * (1 + 0.1 * i));
    r.time_series.value["E"].push_back(2e-3 * i);
  }
  r.diagnostics["energy_balance"] = 0.0123;
  r.diagnostics["momentum_balance"] = -0.004;
  r.diagnostics["events_per_cycle"] = 1.5e6;
  r.diagnostics["overlap_max"] = nan;
  r.messages["stopped"] = "wall time of 12 s reached after 140 of 400 cycles";
  r.messages["note"] = "";
  r.cost = {12.5, 123456789012LL, 4321};
  r.complete = false;
  return r;
}

void check_same(const Result& a, const Result& b) {
  CHECK(a.level == b.level);
  CHECK(a.complete == b.complete);
  CHECK(a.scene.source_text == b.scene.source_text);
  CHECK(a.scene.source_file == b.scene.source_file);
  CHECK(a.scene.overrides == b.scene.overrides);
  CHECK(scene_to_json(a.scene) == scene_to_json(b.scene));
  using Estimates = std::map<std::string, Estimate>;
  for (auto maps : {std::pair<const Estimates*, const Estimates*>{&a.observables, &b.observables},
                    std::pair<const Estimates*, const Estimates*>{&a.power, &b.power}}) {
    REQUIRE(maps.first->size() == maps.second->size());
    for (auto& [k, e] : *maps.first) {
      INFO(k);
      REQUIRE(maps.second->count(k));
      CHECK(same(e.value, maps.second->at(k).value));
      CHECK(same(e.stderr_, maps.second->at(k).stderr_));
    }
  }
  REQUIRE(a.profiles.size() == b.profiles.size());
  for (std::size_t i = 0; i < a.profiles.size(); ++i) {
    INFO("profile " << i);
    CHECK(a.profiles[i].phase_lo == b.profiles[i].phase_lo);
    CHECK(a.profiles[i].phase_hi == b.profiles[i].phase_hi);
    CHECK(same(a.profiles[i].z, b.profiles[i].z));
    REQUIRE(a.profiles[i].field.size() == b.profiles[i].field.size());
    REQUIRE(a.profiles[i].field_stderr.size() == b.profiles[i].field_stderr.size());
    for (auto& [k, v] : a.profiles[i].field) CHECK(same(v, b.profiles[i].field.at(k)));
    for (auto& [k, v] : a.profiles[i].field_stderr) CHECK(same(v, b.profiles[i].field_stderr.at(k)));
  }
  REQUIRE(a.snapshots.size() == b.snapshots.size());
  for (std::size_t i = 0; i < a.snapshots.size(); ++i) {
    INFO("snapshot " << i);
    CHECK(a.snapshots[i].time == b.snapshots[i].time);
    CHECK(a.snapshots[i].phase == b.snapshots[i].phase);
    CHECK(a.snapshots[i].piston_z == b.snapshots[i].piston_z);
    CHECK(same(a.snapshots[i].x, b.snapshots[i].x));
    CHECK(same(a.snapshots[i].z, b.snapshots[i].z));
  }
  CHECK(same(a.time_series.t, b.time_series.t));
  REQUIRE(a.time_series.value.size() == b.time_series.value.size());
  for (auto& [k, v] : a.time_series.value) CHECK(same(v, b.time_series.value.at(k)));
  REQUIRE(a.diagnostics.size() == b.diagnostics.size());
  for (auto& [k, v] : a.diagnostics) {
    INFO(k);
    REQUIRE(b.diagnostics.count(k));
    CHECK(same(v, b.diagnostics.at(k)));
  }
  CHECK(a.messages == b.messages);
  CHECK(a.cost.wall_s == b.cost.wall_s);
  CHECK(a.cost.events == b.cost.events);
  CHECK(a.cost.steps == b.cost.steps);
}

}  // namespace

TEST_CASE("HDF5 round trip of a full Result", "[result_io]") {
  TempDir dir("h5");
  const std::string path = (dir.path / "run.h5").string();
  const Result r = sample_result();
  write_result_file(path, r);
  CHECK(dir.files() == std::vector<std::string>{"run.h5"});  // no .tmp left behind
  const Result back = read_result_file(path);
  check_same(r, back);
  CHECK(back.scene.piston.frequency == 22);  // the overrides survived
  REQUIRE(back.scene.measure.profiles.has_value());
  CHECK(back.scene.measure.profiles->bins == 8);
  // A second write replaces the file atomically.
  Result r2 = sample_result();
  r2.level = "dsmc";
  r2.complete = true;
  r2.profiles.clear();
  r2.snapshots.clear();
  r2.time_series = {};
  r2.messages.clear();
  write_result_file(path, r2);
  CHECK(dir.files() == std::vector<std::string>{"run.h5"});
  check_same(r2, read_result_file(path));
}

TEST_CASE("HDF5 round trip of a minimal Result (embedded default scene)", "[result_io]") {
  TempDir dir("h5min");
  const std::string path = (dir.path / "min.h5").string();
  Result r;
  r.level = "hydro";
  r.scene = default_scene();
  write_result_file(path, r);
  const Result back = read_result_file(path);
  check_same(r, back);
  CHECK(back.observables.empty());
  CHECK(back.profiles.empty());
}

TEST_CASE("a failed HDF5 write leaves neither the file nor a .tmp", "[result_io]") {
  TempDir dir("h5fail");
  const std::string path = (dir.path / "bad.h5").string();
  Result r = sample_result();
  r.time_series.value["t"] = {1.0};  // collides with the time axis: the write must fail
  H5E_auto2_t old_handler;
  void* old_data;
  H5Eget_auto2(H5E_DEFAULT, &old_handler, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the expected failure need not print HDF5's stack
  CHECK_THROWS(write_result_file(path, r));
  H5Eset_auto2(H5E_DEFAULT, old_handler, old_data);
  CHECK(dir.files().empty());
  CHECK_THROWS_AS(read_result_file((dir.path / "missing.h5").string()), InputError);
}

TEST_CASE("JSON summary: keys, values and round trip through a file", "[result_io]") {
  TempDir dir("json");
  const Result r = sample_result();
  const nlohmann::json j = result_to_json(r);
  for (const char* key : {"level", "scene", "observables", "power", "diagnostics", "cost", "complete", "messages"})
    CHECK(j.contains(key));
  CHECK(j["level"] == "particles");
  CHECK(j["complete"] == false);
  for (const char* name : {"P", "N_c", "dI", "T_total", "T_bed", "piston_force"}) {
    INFO(name);
    REQUIRE(j["observables"].contains(name));
    CHECK(j["observables"][name].contains("value"));
    CHECK(j["observables"][name].contains("stderr"));
    CHECK(j["observables"][name]["value"].get<double>() == r.observables.at(name).value);
  }
  CHECK(j["observables"]["P"]["stderr"].get<double>() == 0.004);
  CHECK(j["observables"]["T_bed"]["stderr"].is_null());  // NaN is not JSON: null
  CHECK(j["power"]["injected"]["value"].get<double>() == 0.012);
  CHECK(j["power"]["dissipated"]["value"].get<double>() == 0.0119);
  CHECK(j["cost"]["wall_s"].get<double>() == 12.5);
  CHECK(j["cost"]["events"].get<long long>() == 123456789012LL);
  CHECK(j["cost"]["steps"].get<long long>() == 4321);
  CHECK(j["diagnostics"]["energy_balance"].get<double>() == 0.0123);
  CHECK(j["diagnostics"]["overlap_max"].is_null());
  CHECK(j["messages"]["stopped"] == r.messages.at("stopped"));
  CHECK(j["scene"]["piston"]["frequency"].get<double>() == 22);
  CHECK(j["scene"]["derived"]["N"] == 200);
  REQUIRE(j["profiles"].size() == 3);
  CHECK(j["profiles"][0]["z"].size() == 8);
  CHECK(j["profiles"][0]["n"][7].is_null());
  // Observables that a level did not fill are absent, not zero.
  Result empty;
  empty.level = "hydro";
  empty.scene = default_scene();
  const nlohmann::json e = result_to_json(empty);
  CHECK(e["observables"].empty());
  CHECK(e["power"].empty());
  CHECK_FALSE(e.contains("profiles"));

  const std::string path = (dir.path / "run.json").string();
  write_json_file(path, j);
  CHECK(dir.files() == std::vector<std::string>{"run.json"});
  std::ifstream in(path);
  const nlohmann::json back = nlohmann::json::parse(in);
  CHECK(back == j);
  write_text_file_atomic(path, "replaced\n");
  CHECK(dir.files() == std::vector<std::string>{"run.json"});
  std::ifstream again(path);
  std::string line;
  std::getline(again, line);
  CHECK(line == "replaced");
}
