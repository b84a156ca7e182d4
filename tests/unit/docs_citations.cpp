// Citations point into the repository (docs/architecture.md, "Conventions"): no source, test, script
// or page names a file outside it (the formula sheet and design notes the project started from are
// not in a clone), and every `docs/physics.md §N` cited anywhere is a section of docs/physics.md.
// The tests read the tree from the source directory (ctest runs them there).
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/support/read_text.hpp"

namespace fs = std::filesystem;

namespace {

// The repository's text files: sources, tests, scripts, scenes, pages, build files.
std::vector<fs::path> tree_files() {
  const std::set<std::string> exts{".cpp", ".hpp", ".h", ".md", ".txt", ".py", ".toml", ".in", ".gp", ".sh"};
  const std::set<std::string> names{"Makefile", "CMakeLists.txt", "run", "install-deps", "accuracy-tables"};
  std::vector<fs::path> out;
  for (auto it = fs::recursive_directory_iterator("."); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    if (it->is_directory()) {
      // Build trees and git's own files are not the repository's text.
      if (name == ".git" || name.rfind("build", 0) == 0 || name == "results") it.disable_recursion_pending();
      continue;
    }
    if (exts.count(p.extension().string()) || names.count(name)) out.push_back(p);
  }
  return out;
}

// Lines of `text` matching `pattern`, as "file:line: text".
std::vector<std::string> matching_lines(const fs::path& file, const std::string& text, const std::regex& pattern) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (int line = 1; start <= text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string s = text.substr(start, end - start);
    if (std::regex_search(s, pattern)) out.push_back(file.string() + ":" + std::to_string(line) + ": " + s);
    start = end + 1;
  }
  return out;
}

// A file outside the repository: the formula sheet and design notes the project started from, the
// folder they live in, an absolute path of the machine. Spelled in pieces so that this file does not
// match itself.
std::regex outside_file() {
  const std::string md = "\\.md", shared = std::string("shar") + "ed/";
  return std::regex(std::string("PHYS") + "ICS" + md + "|" + "DESI" + "GN" + md + "|\\.\\./" + shared + "|(^|[^_a-z])" +
                    shared + "|/" + "work/");
}

}  // namespace

TEST_CASE("docs: the tree is found from the test's working directory", "[docs]") {
  REQUIRE(fs::exists("docs/physics.md"));
  REQUIRE(fs::exists("core/io/scene_io.cpp"));
  CHECK(tree_files().size() > 200);
}

TEST_CASE("docs: no citation names a file outside the repository", "[docs]") {
  const std::regex outside = outside_file();
  std::vector<std::string> found;
  for (const fs::path& f : tree_files())
    for (const std::string& hit : matching_lines(f, vgas_test::read_text(f.string()), outside)) found.push_back(hit);
  std::string list;
  for (const auto& hit : found) list += "\n  " + hit;
  INFO("citations of files outside the repository (cite docs/physics.md §N or docs/architecture.md):" << list);
  CHECK(found.empty());
}

TEST_CASE("docs: every docs/physics.md section cited in the tree exists", "[docs]") {
  const std::string page = vgas_test::read_text("docs/physics.md");
  REQUIRE(!page.empty());
  // Headings "## §3 ...", "### §5b.4 ...".
  std::set<std::string> sections;
  const std::regex heading(R"((^|\n)#+ §([0-9]+[a-z]?(\.[0-9]+)?)\s)");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), heading); it != std::sregex_iterator(); ++it)
    sections.insert((*it)[2]);
  REQUIRE(sections.count("1"));
  REQUIRE(sections.count("5b"));
  // A citation: "docs/physics.md §4.5", possibly broken across a comment's lines.
  const std::regex cite(R"(docs/physics\.md(\s|//|#)*§([0-9]+[a-z]?(\.[0-9]+)?))");
  std::map<std::string, std::string> missing;  // section -> first file citing it
  int citations = 0;
  for (const fs::path& f : tree_files()) {
    const std::string text = vgas_test::read_text(f.string());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), cite); it != std::sregex_iterator(); ++it) {
      ++citations;
      const std::string section = (*it)[2];
      if (!sections.count(section)) missing.emplace(section, f.string());
    }
  }
  CHECK(citations > 100);
  std::string list;
  for (const auto& [section, file] : missing) list += "\n  §" + section + " (cited in " + file + ")";
  INFO("sections cited but not headings of docs/physics.md:" << list);
  CHECK(missing.empty());
}

TEST_CASE("docs: the citation checks fail on a citation of an absent section or an outside file", "[docs]") {
  // The patterns above, on made-up lines: they must see what they are for.
  const std::regex cite(R"(docs/physics\.md(\s|//|#)*§([0-9]+[a-z]?(\.[0-9]+)?))");
  std::smatch m;
  const std::string broken = "see docs/physics.md\n//   §5b.4 for the walls";
  REQUIRE(std::regex_search(broken, m, cite));
  CHECK(m[2] == "5b.4");
  const std::regex outside = outside_file();
  CHECK(std::regex_search(std::string("(PHYS") + "ICS.md §3)", outside));
  CHECK(std::regex_search(std::string("the DESI") + "GN.md notes", outside));
  CHECK(std::regex_search(std::string("../") + "shar" + "ed/seed", outside));
  CHECK_FALSE(std::regex_search(std::string("std::shared_ptr and docs/physics.md §3"), outside));
}
