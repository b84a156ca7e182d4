// A quick paper run on a small grid produces a complete report, and a rerun reuses every point.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compare/commands.hpp"

using namespace vgas::compare;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("vgas paper --quick on Fig. 1 and 2b writes a complete report", "[compare][paper][slow]") {
  const auto dir = std::filesystem::temp_directory_path() / "vgas_paper_test";
  std::filesystem::remove_all(dir);
  PaperOptions o;
  o.common.threads = 2;
  o.common.quiet = true;
  o.figures = {"1", "2b"};
  o.levels = {"particles"};
  o.out_dir = dir.string();
  REQUIRE(run_paper(o) == 0);
  const std::string report = slurp((dir / "REPORT.md").string());
  CHECK_THAT(report, Catch::Contains("| 1 | - | r(v) is continuous"));
  CHECK_THAT(report, Catch::Contains("| 2b | particles |"));
  CHECK_THAT(report, Catch::Contains("momentum balance"));
  CHECK_THAT(report, Catch::Contains("0 failed"));
  CHECK_FALSE(report.find("not measured |") != std::string::npos);
  for (auto f : {"figures/fig1_restitution.png", "figures/gravity_rv_particles_P.png", "figures/gravity_rv_particles_theta.png",
                 "data/gravity_rv.h5", "data/gravity_rv.csv", "data/gravity_rv_fits.csv"})
    CHECK(std::filesystem::exists(dir / f));
  // Rerun: every point is reused.
  REQUIRE(run_paper(o) == 0);
  CHECK_THAT(slurp((dir / "REPORT.md").string()), Catch::Contains("25 points (25 reused"));
}
