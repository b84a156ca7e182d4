// The guards of core/io/output_file, core/scene/value_range and core/run/non_finite (issue 29).
#include <catch2/catch.hpp>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/io/output_file.hpp"
#include "core/run/non_finite.hpp"
#include "core/scene/errors.hpp"
#include "core/scene/value_range.hpp"
#include "tests/support/temp_dir.hpp"

using namespace vgas;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

TEST_CASE("existing_format tells the formats vgas writes apart by their first bytes", "[core][outputs]") {
  vgas_test::TempDir dir("formats");
  auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return dir / name;
  };
  CHECK(existing_format(dir / "absent") == OutputFormat::any);
  CHECK(existing_format(write("empty", "")) == OutputFormat::any);
  CHECK(existing_format(write("h5", std::string("\x89HDF\r\n\x1a\n\0\0", 10))) == OutputFormat::hdf5);
  CHECK(existing_format(write("json", "  {\n  \"a\": 1}\n")) == OutputFormat::json);
  CHECK(existing_format(write("csv", "level,layers,frequency,V\nparticles,1,20,2\n")) == OutputFormat::csv);
  CHECK(existing_format(write("xyz", "200\nLattice=...\n")) == OutputFormat::xyz);
  CHECK(existing_format(write("png", "\x89PNG\r\n")) == OutputFormat::png);
  CHECK(existing_format(write("gif", "GIF89a")) == OutputFormat::gif);
  CHECK(existing_format(write("svg", "<?xml version=\"1.0\"?>\n<svg width=\"9\">")) == OutputFormat::svg);
  CHECK(existing_format(write("toml", "[box]\nwidth = 0.2\n")) == OutputFormat::text);
  CHECK(existing_format(write("bin", std::string("ab\0cd", 5))) == OutputFormat::other);
}

TEST_CASE("check_output_path refuses another kind, a read-only file, a folder name, and leaves the file untouched", "[core][outputs]") {
  vgas_test::TempDir dir("guard");
  std::ofstream(dir / "scene.toml") << "[box]\nwidth = 0.2\n";
  CHECK_THROWS_WITH(check_output_path(dir / "scene.toml", "--json", OutputFormat::json),
                    Contains("exists and holds text data, not JSON"));
  CHECK_NOTHROW(check_output_path(dir / "scene.toml", "--out", OutputFormat::text));
  std::ofstream(dir / "ro.json") << "{}\n";
  fs::permissions(dir / "ro.json", fs::perms::owner_read);
  CHECK_THROWS_WITH(check_output_path(dir / "ro.json", "--json", OutputFormat::json), Contains("is read-only (mode 0400)"));
  CHECK_THROWS_WITH(AtomicOutput(dir / "ro.json"), Contains("is read-only"));  // at write time too
  struct stat st;
  REQUIRE(::stat((dir / "ro.json").c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0400);
  CHECK_THROWS_WITH(check_output_path(dir / "sub/", "--out"), Contains("ends in '/'"));
  CHECK_FALSE(fs::exists(dir / "sub"));
  CHECK_THROWS_WITH(check_output_path("", "--out"), Contains("is empty"));
  // Without probing (--dry-run) nothing is created.
  CHECK_NOTHROW(check_output_path(dir / "new/deeper/x.h5", "--out", OutputFormat::hdf5, false));
  CHECK_FALSE(fs::exists(dir / "new"));
}

TEST_CASE("check_planned_outputs refuses two outputs on one file, naming both roles", "[core][outputs]") {
  vgas_test::TempDir dir("planned");
  CHECK_THROWS_WITH(check_planned_outputs({{dir / "s.h5", "--out", OutputFormat::hdf5},
                                           {dir / "./s.csv", "the CSV summary of --out", OutputFormat::csv},
                                           {dir / "s.csv", "--json", OutputFormat::json}}),
                    Contains("--json: is also the CSV summary of --out"));
  std::ofstream(dir / "in.h5") << "x";
  CHECK_THROWS_WITH(check_planned_outputs({{dir / "in.h5", "the input", OutputFormat::any, true},
                                           {dir / "../" + dir.path.filename().string() + "/in.h5", "--xyz", OutputFormat::xyz}}),
                    Contains("is also the input"));
}

TEST_CASE("AtomicOutput never follows a symbolic link put at its temporary's name", "[core][outputs][security]") {
  vgas_test::TempDir dir("tmp_link");
  std::ofstream(dir / "victim") << "kept";
  AtomicOutput out(dir / "target.txt");
  fs::remove(out.temp_path());
  fs::create_symlink(dir / "victim", out.temp_path());
  CHECK_THROWS(out.write("overwrite"));
  std::ifstream in(dir / "victim");
  std::string text;
  std::getline(in, text);
  CHECK(text == "kept");
}

TEST_CASE("value ranges: A:B:STEP rounded to the written decimals, duplicates merged, size bounded", "[core][grid]") {
  const auto v = parse_value_range("0.1:0.9:0.1", "--layers");
  REQUIRE(v.size() == 9);
  CHECK(v[2] == 0.3);  // not 0.30000000000000004
  CHECK(v[6] == 0.7);
  CHECK(parse_value_range("1e-3:5e-3:1e-3", "--layers")[2] == 0.003);
  CHECK(parse_value_range("10:30:2", "--freq").size() == 11);
  CHECK(parse_value_range("2,1,2,1,3", "--freq") == std::vector<double>{2, 1, 3});
  CHECK_THROWS_WITH(parse_value_range("0.5:3e9:0.5", "--layers"), Contains("holds more than 10000 values"));
  CHECK_THROWS_WITH(parse_value_range("1:1e300:1e-300", "--layers"), Contains("holds more than 10000 values"));
  CHECK(parse_value_range("1:10000:1", "--layers").size() == 10000);
}

TEST_CASE("a non-finite observable, power or error makes a result incomplete, naming it", "[core][non_finite]") {
  Result r;
  r.observables["P"] = Estimate{0.4, 0.01};
  flag_non_finite(r);
  CHECK(r.complete);
  CHECK(r.messages.count("non_finite") == 0);
  r.observables["T_total"] = Estimate{std::nan(""), 0.1};
  r.observables["piston_force"] = Estimate{1.0, INFINITY};
  r.power["injected"] = Estimate{std::nan(""), std::nan("")};
  flag_non_finite(r);
  CHECK_FALSE(r.complete);
  CHECK(r.messages.at("non_finite") ==
        "not finite (NaN or infinite), so the result is incomplete: T_total, piston_force (its error), power.injected (and its error)");
}
