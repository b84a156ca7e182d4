// docs/cli.md against the built executable's help: every subcommand has its section, every flag and
// positional of `vgas --help` and `vgas SUB --help` has its row in that section, no row names one
// the help does not, and a default the help shows is the row's (docs/cli.md says so).
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/support/cli_run.hpp"
#include "tests/support/read_text.hpp"

namespace {

struct Argument {
  std::string name;      // "--level", or a positional's name
  std::string fallback;  // the default the help shows, or empty
};

std::vector<std::string> help_lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// CLI11's help: "Positionals:" then "  name TYPE ...", "Options:" then "  -l,--level TYPE=default  text",
// "Subcommands:" then "  name  text". The value spec is what follows the name up to two spaces; a
// default is what follows its last '=' when the spec starts with a CLI11 type (TEXT, INT, FLOAT).
struct Help {
  std::vector<Argument> arguments;
  std::vector<std::string> subcommands;
};

Help parse_help(const std::string& text) {
  Help h;
  std::string part;
  const std::regex option(R"(^  (?:-[A-Za-z],)?(--[a-z][a-z0-9-]*)(.*?)(?:\s{2,}|$))");
  const std::regex positional(R"(^  ([a-z][a-z_]*) ([A-Z]+.*?)(?:\s{2,}|$))");
  const std::regex subcommand(R"(^  ([a-z][a-z-]*)\s{2,})");
  for (const auto& line : help_lines_of(text)) {
    if (!line.empty() && line[0] != ' ') {
      part = line;
      continue;
    }
    std::smatch m;
    if (part == "Options:" && std::regex_search(line, m, option)) {
      std::string spec = m[2], fallback;
      const bool typed = std::regex_search(spec, std::regex(R"(^ (TEXT|INT|FLOAT))"));
      // A long spec meets its description after one space ("TEXT=results/paper output folder").
      if (typed && spec.find('=') != std::string::npos) {
        fallback = spec.substr(spec.rfind('=') + 1);
        fallback = fallback.substr(0, fallback.find(' '));
      }
      h.arguments.push_back({m[1], fallback});
    } else if (part == "Positionals:" && std::regex_search(line, m, positional)) {
      h.arguments.push_back({m[1], ""});
    } else if (part == "Subcommands:" && std::regex_search(line, m, subcommand)) {
      h.subcommands.push_back(m[1]);
    }
  }
  return h;
}

// docs/cli.md: sections "## `vgas SUB ...`" (and "## Global options"), each with a table whose first
// cell names the argument in backticks ("`-l`, `--level`" or "`scene`") and whose second cell holds
// its value and default.
struct Row {
  std::string value;
};
std::map<std::string, std::map<std::string, Row>> page_sections(const std::string& page) {
  std::map<std::string, std::map<std::string, Row>> out;
  std::string section;
  const std::regex heading(R"(^## (?:`vgas ([a-z]+)|(Global options)))");
  const std::regex name(R"(`([^`]+)`)");
  for (const auto& line : help_lines_of(page)) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) {
      section = m[1].matched ? std::string(m[1]) : "vgas";
      out[section];
      continue;
    }
    if (section.empty() || line.rfind("| `", 0) != 0) continue;
    const std::size_t first = line.find('|', 1), second = line.find('|', first + 1);
    const std::string names = line.substr(1, first - 1), value = line.substr(first + 1, second - first - 1);
    for (auto it = std::sregex_iterator(names.begin(), names.end(), name); it != std::sregex_iterator(); ++it) {
      const std::string n = (*it)[1];
      if (n.rfind("--", 0) == 0 || n[0] != '-') out[section][n] = {value};
    }
  }
  return out;
}

std::vector<std::string> problems_of(const std::string& section, const std::vector<Argument>& help,
                                     const std::map<std::string, Row>& rows, bool help_row_needed) {
  std::vector<std::string> out;
  std::set<std::string> known;
  for (const auto& a : help) {
    known.insert(a.name);
    if (a.name == "--help" && !help_row_needed) continue;
    const auto it = rows.find(a.name);
    if (it == rows.end()) {
      out.push_back(section + ": " + a.name + " is in the help, not in docs/cli.md");
      continue;
    }
    if (!a.fallback.empty() && it->second.value.find(a.fallback) == std::string::npos)
      out.push_back(section + ": " + a.name + ": the help's default " + a.fallback + " is not in the row ('" +
                    it->second.value + "')");
  }
  for (const auto& [n, row] : rows)
    if (!known.count(n)) out.push_back(section + ": docs/cli.md has a row for " + n + ", which the help does not list");
  return out;
}

}  // namespace

TEST_CASE("cli reference: docs/cli.md has every subcommand and flag of the help, with its default", "[cli]") {
  const auto sections = page_sections(vgas_test::read_text(std::string(VGAS_SOURCE_DIR) + "/docs/cli.md"));
  REQUIRE(sections.count("vgas"));
  const auto top = cli_test::run_vgas("--help");
  REQUIRE(top.status == 0);
  const Help global = parse_help(top.output);
  REQUIRE(global.subcommands.size() >= 8);
  std::vector<std::string> problems = problems_of("vgas", global.arguments, sections.at("vgas"), true);
  for (const auto& sub : global.subcommands) {
    if (!sections.count(sub)) {
      problems.push_back(sub + ": a subcommand without its section '## `vgas " + sub + " ...`'");
      continue;
    }
    const auto out = cli_test::run_vgas(sub + " --help");
    REQUIRE(out.status == 0);
    const Help h = parse_help(out.output);
    CHECK(!h.arguments.empty());
    for (const auto& p : problems_of(sub, h.arguments, sections.at(sub), false)) problems.push_back(p);
  }
  for (const auto& [s, rows] : sections)
    if (s != "vgas" && std::find(global.subcommands.begin(), global.subcommands.end(), s) == global.subcommands.end())
      problems.push_back(s + ": a section of docs/cli.md for a subcommand the help does not list");
  std::string list;
  for (const auto& p : problems) list += "\n  " + p;
  INFO(list);
  CHECK(problems.empty());
}

TEST_CASE("cli reference: the comparison fails on a missing row, a stale row, a wrong default", "[cli]") {
  const Help h = parse_help(
      "Positionals:\n  scene TEXT                  scene TOML file\n\nOptions:\n"
      "  -h,--help                   Print this help message and exit\n"
      "  --set KEY=VALUE ...         override\n"
      "  -l,--level TEXT=particles   particles, dsmc or hydro\n"
      "  --phase-bins INT:INT in [1 - 1000]=16\n                              windows\n"
      "  -o,--out TEXT=results/paper output folder\n"
      "Subcommands:\n  check                       print\n");
  REQUIRE(h.arguments.size() == 6);
  CHECK(h.arguments[2].fallback.empty());  // KEY=VALUE is no default
  CHECK(h.arguments[3].fallback == "particles");
  CHECK(h.arguments[4].fallback == "16");
  CHECK(h.arguments[5].fallback == "results/paper");
  CHECK(h.subcommands == std::vector<std::string>{"check"});
  const auto rows = page_sections(
      "## `vgas run [scene]`\n\n| argument | value | meaning |\n|---|---|---|\n"
      "| `scene` | file | x |\n| `--set` | KEY=VALUE | x |\n| `-l`, `--level` | (particles) | x |\n"
      "| `--phase-bins` | INT (16) | x |\n| `-o`, `--out` | folder (results/paper) | x |\n")["run"];
  CHECK(problems_of("run", h.arguments, rows, false).empty());
  auto missing = rows;
  missing.erase("--set");
  CHECK(problems_of("run", h.arguments, missing, false).size() == 1);
  auto stale = rows;
  stale["--colour"] = {"x"};
  CHECK(problems_of("run", h.arguments, stale, false).size() == 1);
  auto wrong = rows;
  wrong["--level"] = {"(dsmc)"};
  CHECK(problems_of("run", h.arguments, wrong, false).size() == 1);
}
