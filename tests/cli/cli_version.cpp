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
  // The commit of the source tree (the build reads it at every build; "unknown" outside git).
  auto head = shell("git -C '" + std::string(VGAS_SOURCE_DIR) + "' rev-parse HEAD 2>/dev/null").output;
  while (!head.empty() && (head.back() == '\n' || head.back() == '\r')) head.pop_back();
  if (head.size() == 40) CHECK_THAT(v.output, Contains("git commit  " + head));
  else CHECK_THAT(v.output, Contains("git commit  unknown"));
}
