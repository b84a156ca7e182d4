// docs/results.md against what the levels report: every level is run (`vgas run --json`) on tiny
// scenes that exercise the optional measurements, the neighbour lists, a precision target with its
// cap and its upper bound, the DSMC clustering warning, [tc] where it is ignored, the continuum
// models (steady, cycle-resolved, anisotropic); every observable, power channel, diagnostic, message and profile field of their Results
// must have a row with a unit, and every row must name something the sources write (a quoted
// literal in core/, particles/, dsmc/, hydro/, compare/ or app/; for a row `X_suffix`, a literal ending
// in "_suffix").
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "particles/neighbour_choice.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/read_text.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

struct Row {
  std::string unit, levels;
};

// The page's rows: "| `name` | unit | levels | meaning |".
std::map<std::string, Row> page_rows(const std::string& page) {
  std::map<std::string, Row> out;
  const std::regex row(R"(^\| `([A-Za-z0-9_]+)` \| ([^|]*) \| ([^|]*) \|)");
  std::size_t start = 0;
  while (start < page.size()) {
    const std::size_t end = std::min(page.find('\n', start), page.size());
    const std::string line = page.substr(start, end - start);
    start = end + 1;
    std::smatch m;
    if (std::regex_search(line, m, row)) out[m[1]] = {m[2], m[3]};
  }
  return out;
}

// A name's row: its own, or a pattern row "X_suffix" whose suffix it ends with.
const Row* row_for(const std::map<std::string, Row>& rows, const std::string& name) {
  if (auto it = rows.find(name); it != rows.end()) return &it->second;
  for (const auto& [key, row] : rows)
    if (key.rfind("X_", 0) == 0 && name.size() > key.size() - 1 &&
        name.compare(name.size() - (key.size() - 1), key.size() - 1, key.substr(1)) == 0)
      return &row;
  return nullptr;
}

std::string source_text() {
  std::string all;
  for (const char* dir : {"core", "particles", "dsmc", "hydro", "compare", "app"})
    for (const auto& e : fs::recursive_directory_iterator(std::string(VGAS_SOURCE_DIR) + "/" + dir))
      if (e.is_regular_file() && (e.path().extension() == ".cpp" || e.path().extension() == ".hpp"))
        all += vgas_test::read_text(e.path().string());
  return all;
}

// Names a Result's JSON carries.
std::set<std::string> names_in(const nlohmann::json& r) {
  std::set<std::string> out;
  for (const char* part : {"observables", "power", "diagnostics", "messages"})
    if (r.contains(part))
      for (const auto& [k, v] : r[part].items()) out.insert(k);
  if (r.contains("profiles"))
    for (const auto& set : r["profiles"])
      for (const auto& [k, v] : set.items())
        if (k != "z" && k != "phase_lo" && k != "phase_hi" && k.find("_stderr") == std::string::npos) out.insert(k);
  return out;
}

}  // namespace

TEST_CASE("results reference: docs/results.md has a row with a unit for every name a Result carries", "[cli]") {
  const auto rows = page_rows(vgas_test::read_text(std::string(VGAS_SOURCE_DIR) + "/docs/results.md"));
  REQUIRE(rows.size() > 100);
  vgas_test::TempDir dir("results_reference");
  const std::string quick = " --set run.cycles=20 --set run.batches=5 --set run.transient=2 --set measure.clustering=true";
  // The list engines' names (events_list_rebuild, list_shell_over_d) only where they are built
  // (VGAS_NEIGHBOUR_LISTS=ON); the default build runs that scene on cells.
  const std::string lists = vgas::particles::neighbour_lists_built ? " --set particles.neighbours=lists" : "";
  const std::vector<std::string> runs{
      "-l particles" + quick + " --set measure.profiles.phase_bins=2 --set run.rel_error=0.2",
      "-l particles" + quick + lists + " --set run.rel_error=0.0001 --set run.max_cycles=45 --set tc.time=1e-5",
      "-l dsmc" + quick + " --set tc.time=1e-5",
      "-l hydro --set tc.time=1e-5 --set hydro.cells=50",
      "-l hydro --set hydro.model=steady --set measure.profiles.phase_bins=2",
      "-l hydro --set hydro.model=anisotropic --set hydro.cells=50",
  };
  std::map<std::string, std::string> seen;  // name -> the run it came from
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string json = dir / ("r" + std::to_string(i) + ".json");
    const auto out = cli_test::run_vgas("-q run " + runs[i] + " --json '" + json + "'");
    INFO(runs[i] << "\n" << out.output);
    REQUIRE(fs::exists(json));
    const auto r = nlohmann::json::parse(vgas_test::read_text(json));
    for (const auto& n : names_in(r)) seen.emplace(n, runs[i]);
  }
  // The runs reach what they are for.
  for (const char* n : {"P_stderr_upper_factor", "rel_error_cap_hit", "clustering", "tc", "ignored", "profiles",
                        "steady_P", "newton_iterations", "u_z", "Kn"})
    CHECK(seen.count(n));
  if (vgas::particles::neighbour_lists_built) CHECK(seen.count("events_list_rebuild"));
  std::vector<std::string> problems;
  for (const auto& [name, run] : seen) {
    const Row* row = row_for(rows, name);
    if (!row) problems.push_back(name + ": reported (vgas run " + run + "), no row in docs/results.md");
    else if (row->unit.find_first_not_of(' ') == std::string::npos) problems.push_back(name + ": no unit");
  }
  const std::string sources = source_text();
  for (const auto& [key, row] : rows) {
    // A pattern row's suffix ends some literal ("P_tau_int_cycles", or "_drift_relative" appended).
    const std::string literal = key.rfind("X_", 0) == 0 ? key.substr(1) + "\"" : "\"" + key + "\"";
    if (sources.find(literal) == std::string::npos) problems.push_back(key + ": a row, but no source writes " + literal);
  }
  std::string list;
  for (const auto& p : problems) list += "\n  " + p;
  INFO(list);
  CHECK(problems.empty());
}

TEST_CASE("results reference: a pattern row covers its names, and only those", "[cli]") {
  const auto rows = page_rows("| `X_tau_int_cycles` | cycles | p | x |\n| `P` | N/m | p | x |\n");
  CHECK(row_for(rows, "P_tau_int_cycles") != nullptr);
  CHECK(row_for(rows, "T_total_tau_int_cycles") != nullptr);
  CHECK(row_for(rows, "P") != nullptr);
  CHECK(row_for(rows, "tau_int_cycles") == nullptr);
  CHECK(row_for(rows, "N_c") == nullptr);
}
