// `vgas accuracy --observables`: a bad name exits 2 before any run, naming the option and the
// allowed observables (issue 13).
#include <catch2/catch.hpp>

#include "tests/support/cli_run.hpp"

using namespace cli_test;

TEST_CASE("accuracy refuses an unknown observable, naming --observables and the allowed list", "[cli][errors]") {
  const Outcome o = run_vgas("accuracy --observables P,Tbed --out /tmp/vgas-cli-accuracy-never --quiet");
  CHECK(o.status == 2);
  CHECK(o.output.find("--observables") != std::string::npos);
  CHECK(o.output.find("\"Tbed\" is not an observable") != std::string::npos);
  CHECK(o.output.find("allowed: P, N_c, dI, T_total, T_bed, piston_force, profile") != std::string::npos);
}
