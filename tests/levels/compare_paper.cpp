// A quick paper run at the particle level makes every claim row of the table and every figure it
// lists, and a rerun reuses every point.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "compare/commands.hpp"
#include "compare/paper_claims.hpp"
#include "tests/support/read_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace vgas::compare;

TEST_CASE("vgas paper --quick at the particle level writes every claim and figure, and resumes", "[compare][paper][slow]") {
  // Per process: two suites run at once (two checkouts on one machine) shared a fixed folder.
  const vgas_test::TempDir temp("paper");
  const auto dir = temp.path;
  PaperOptions o;
  o.common.threads = 2;
  o.common.quiet = true;
  o.levels = {"particles"};
  o.out_dir = dir.string();
  REQUIRE(run_paper(o) == 0);
  const std::string report = vgas_test::read_text((dir / "REPORT.md").string());
  CHECK_THAT(report, Catch::Contains("## Summary"));
  CHECK_THAT(report, Catch::Contains(" 0 failed"));
  // Every claim object gives a row in the summary, with a verdict at the particle level.
  for (const ClaimSpec& c : paper_claim_table()) {
    INFO(c.id);
    CHECK_THAT(report, Catch::Contains("| " + c.id + " | " + c.figure + " |"));
    CHECK_THAT(report, Catch::Contains("| " + c.id + " | " + c.figure + " | " + (c.scans.empty() || !c.undecidable.empty() ? "-" : "particles") + " |"));
  }
  // Every figure the report links exists and is not empty.
  const std::regex link(R"(\]\((figures/[^)]+)\))");
  int figures = 0;
  for (std::sregex_iterator it(report.begin(), report.end(), link), end; it != end; ++it, ++figures) {
    const auto file = dir / (*it)[1].str();
    INFO(file);
    CHECK(std::filesystem::exists(file));
    CHECK(std::filesystem::file_size(file) > 0);
  }
  CHECK(figures >= 10);
  // Rerun: every point is reused.
  REQUIRE(run_paper(o) == 0);
  const std::string again = vgas_test::read_text((dir / "REPORT.md").string());
  std::smatch m;
  REQUIRE(std::regex_search(again, m, std::regex(R"((\d+) points \((\d+) reused)")));
  CHECK(m[1].str() == m[2].str());
  CHECK(std::stoi(m[1].str()) > 200);
}
