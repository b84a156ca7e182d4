// `vgas --version` (issue 16): the version, the git commit the binary was built from, the build
// type and the features.
#include <catch2/catch.hpp>

#include "tests/support/cli_run.hpp"

using Catch::Matchers::Contains;
using cli_test::run_vgas;
using cli_test::shell;

TEST_CASE("vgas --version prints the version, the git commit, the build type and MPI", "[cli][version]") {
  const auto v = run_vgas("--version");
  INFO(v.output);
  CHECK(v.status == 0);
  CHECK_THAT(v.output, Contains("vgas " VGAS_VERSION));
  CHECK_THAT(v.output, Contains("build type"));
#ifdef VGAS_MPIEXEC
  CHECK_THAT(v.output, Contains("MPI         yes"));
#else
  CHECK_THAT(v.output, Contains("MPI         no"));
#endif
  // The commit the binary was built from (read at every build; "unknown" outside git): HEAD, or
  // an ancestor of it when commits were made since the last build.
  const std::string git = "git -C '" + std::string(VGAS_SOURCE_DIR) + "' ";
  const bool in_git = shell(git + "rev-parse HEAD > /dev/null 2>&1").status == 0;
  const std::string tag = "git commit  ";
  const auto at = v.output.find(tag);
  REQUIRE(at != std::string::npos);
  const std::string commit = v.output.substr(at + tag.size(), 40);
  if (!in_git) {
    CHECK(commit.rfind("unknown", 0) == 0);
    return;
  }
  REQUIRE(commit.find_first_not_of("0123456789abcdef") == std::string::npos);
  CHECK(shell(git + "merge-base --is-ancestor " + commit + " HEAD").status == 0);
}
