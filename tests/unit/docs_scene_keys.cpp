// docs/scenes.md's key table against the loader (core/io/scene_io.hpp, scene_keys()): a row for every
// key the loader accepts with the registered levels' sections and the built-in laws, no row for a
// key it does not accept, each row's default and allowed range the loader's own, a unit and the
// levels that read it.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "tests/support/read_text.hpp"

namespace {

struct Row {
  std::string key, unit, fallback, allowed, levels, meaning;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::string strip(std::string s, char c) {
  std::string out;
  for (char x : s)
    if (x != c) out += x;
  return out;
}

// The rows of the table whose first cell is a `key` (cells split at unescaped '|').
std::map<std::string, Row> key_table(const std::string& page) {
  std::map<std::string, Row> rows;
  std::size_t start = 0;
  while (start < page.size()) {
    const std::size_t end = std::min(page.find('\n', start), page.size());
    const std::string line = page.substr(start, end - start);
    start = end + 1;
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') cell += '|', ++i;
      else if (line[i] == '|') cells.push_back(trim(cell)), cell.clear();
      else cell += line[i];
    }
    if (cells.size() < 6) continue;
    Row r{strip(cells[0], '`'), cells[1], cells[2], cells[3], cells[4], cells[5]};
    rows[r.key] = r;
  }
  return rows;
}

bool same_value(const std::string& loader, const std::string& documented) {
  const std::string doc = strip(strip(documented, '`'), '"');
  try {
    std::size_t a = 0, b = 0;
    const double x = std::stod(loader, &a), y = std::stod(doc, &b);
    if (a == loader.size() && b == doc.size()) return std::abs(x - y) <= 1e-12 * std::abs(x);
  } catch (const std::exception&) {
  }
  return loader == doc;
}

// What is wrong with the table for these keys; empty when it documents them all, and only them.
std::vector<std::string> table_problems(const std::vector<vgas::SceneKey>& keys, const std::map<std::string, Row>& rows,
                                        const std::set<std::string>& level_names) {
  std::vector<std::string> out;
  std::set<std::string> accepted;
  for (const auto& k : keys) {
    accepted.insert(k.key);
    const auto it = rows.find(k.key);
    if (it == rows.end()) {
      out.push_back(k.key + ": accepted by the loader, no row (default " + (k.fallback.empty() ? "—" : k.fallback) +
                    ", allowed: " + k.allowed + ")");
      continue;
    }
    const Row& r = it->second;
    if (k.fallback.empty() ? r.fallback.rfind("—", 0) != 0 : !same_value(k.fallback, r.fallback))
      out.push_back(k.key + ": default '" + r.fallback + "', the loader's " + (k.fallback.empty() ? "none (—)" : k.fallback));
    if (!k.allowed.empty() && strip(r.allowed, '`') != k.allowed)
      out.push_back(k.key + ": allowed '" + r.allowed + "', the loader's '" + k.allowed + "'");
    if (r.unit.empty()) out.push_back(k.key + ": no unit (— for a word, 1 for a number without one)");
    if (r.meaning.empty()) out.push_back(k.key + ": no meaning");
    // Levels: "all" or a list of level names; a level's own section is read by that level alone.
    std::set<std::string> named;
    std::string word;
    for (char c : r.levels + ",") {
      if (c == ',') {
        if (!trim(word).empty()) named.insert(trim(word));
        word.clear();
      } else {
        word += c;
      }
    }
    const std::string section = k.key.substr(0, k.key.find('.'));
    bool known = !named.empty();
    for (const auto& n : named) known = known && (n == "all" || level_names.count(n));
    if (!known) out.push_back(k.key + ": levels '" + r.levels + "' (allowed: all, or level names)");
    if (level_names.count(section) && named != std::set<std::string>{section})
      out.push_back(k.key + ": levels '" + r.levels + "', read by " + section + " alone");
  }
  for (const auto& [key, row] : rows)
    if (!accepted.count(key)) out.push_back(key + ": a row, but the loader does not accept it");
  return out;
}

std::set<std::string> registered_level_names() {
  std::set<std::string> out;
  for (const auto& name : vgas::compare::level_names()) out.insert(name);
  return out;
}

}  // namespace

TEST_CASE("docs: the loader lists every key it accepts, with defaults and ranges", "[docs]") {
  const auto keys = vgas::scene_keys(vgas::compare::scene_sections());
  std::map<std::string, vgas::SceneKey> by_key;
  for (const auto& k : keys) by_key[k.key] = k;
  // Spot checks against the readers (core/io/scene_io.cpp, the levels' settings.cpp, the laws).
  REQUIRE(by_key.count("box.width"));
  CHECK(by_key["box.width"].fallback == "0.2");
  CHECK(by_key["box.width"].allowed == "width > 0 (m)");
  REQUIRE(by_key.count("box.height"));
  CHECK(by_key["box.height"].fallback.empty());  // optional, no default
  CHECK(by_key["box.height"].allowed == "height > 0 (m)");
  CHECK(by_key.count("restitution.r"));   // the constant law's parameter, though not the default law
  CHECK(by_key.count("restitution.v0"));
  CHECK(by_key.count("wall_restitution.r0"));
  CHECK(by_key["measure.profiles"].kind == "table");
  CHECK(by_key["measure.profiles.bins"].fallback == "60");
  CHECK(by_key["dsmc.sim_per_real"].fallback == "4");
  CHECK(by_key["hydro.model"].allowed == "\"auto\", \"steady\", \"cycle\", \"anisotropic\"");
  CHECK(by_key.count("particles.neighbours"));
  for (const auto& k : keys) {
    INFO(k.key);
    CHECK(!k.kind.empty());  // every key the readers accept was read by a typed call
  }
  // Listing reads no file: the same keys whether or not a scene would set them.
  CHECK(vgas::scene_keys(vgas::compare::scene_sections()).size() == keys.size());
}

TEST_CASE("docs: docs/scenes.md has a row for every scene key the loader accepts", "[docs]") {
  const std::string page = vgas_test::read_text("docs/scenes.md");
  REQUIRE(!page.empty());
  const auto rows = key_table(page);
  REQUIRE(rows.size() > 50);
  const auto problems = table_problems(vgas::scene_keys(vgas::compare::scene_sections()), rows, registered_level_names());
  std::string list;
  for (const auto& p : problems) list += "\n  " + p;
  INFO("docs/scenes.md's key table and the loader disagree:" << list);
  CHECK(problems.empty());
}

TEST_CASE("docs: the key-table check fails on a key without its row, a stale row, a wrong default", "[docs]") {
  const std::set<std::string> levels{"particles", "dsmc", "hydro"};
  std::map<std::string, Row> rows;
  rows["box.width"] = {"box.width", "m", "0.20", "width > 0 (m)", "all", "L"};
  const std::vector<vgas::SceneKey> keys{{"box.width", "number", "0.2", "width > 0 (m)"}};
  CHECK(table_problems(keys, rows, levels).empty());
  // A key added to the loader without its row.
  auto more = keys;
  more.push_back({"box.depth", "number", "0.01", "depth > 0 (m)"});
  CHECK(table_problems(more, rows, levels).size() == 1);
  // A row the loader does not accept.
  auto stale = rows;
  stale["box.colour"] = {"box.colour", "—", "\"grey\"", "\"grey\"", "all", "nothing"};
  CHECK(table_problems(keys, stale, levels).size() == 1);
  // A wrong default, a wrong range, a level section read by the wrong level.
  auto wrong = rows;
  wrong["box.width"].fallback = "0.25";
  wrong["box.width"].allowed = "width >= 0 (m)";
  CHECK(table_problems(keys, wrong, levels).size() == 2);
  std::map<std::string, Row> dsmc_rows{{"dsmc.cells_x", {"dsmc.cells_x", "1", "0", "an integer in [0, 9]", "all", "c"}}};
  CHECK(table_problems({{"dsmc.cells_x", "integer", "0", "an integer in [0, 9]"}}, dsmc_rows, levels).size() == 1);
}
