// Options refused before any run (exit 2), naming the option and what is allowed: `vgas accuracy
// --observables`, `scan --theta-error/--theta-of`, `closure --levels`.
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

TEST_CASE("scan --theta-error refuses a target out of range or a single frequency, naming --theta-error", "[cli][errors]") {
  const Outcome zero = run_vgas("scan data/scenes/default.toml --layers 1 --freq 10:30:10 --theta-error 0 --out /tmp/vgas-cli-theta-never.h5 --quiet");
  CHECK(zero.status == 2);
  CHECK(zero.output.find("--theta-error") != std::string::npos);
  const Outcome one = run_vgas("scan data/scenes/default.toml --layers 1 --freq 20 --theta-error 0.05 --out /tmp/vgas-cli-theta-never.h5 --quiet");
  CHECK(one.status == 2);
  CHECK(one.output.find("--theta-error") != std::string::npos);
  CHECK(one.output.find("two or more frequencies") != std::string::npos);
}

TEST_CASE("scan --theta-of refuses what no level can target, naming --theta-of and the allowed list", "[cli][errors]") {
  const Outcome o = run_vgas("scan data/scenes/default.toml --layers 1 --freq 10:30:10 --theta-error 0.05 "
                             "--theta-of P,clustering_contrast --out /tmp/vgas-cli-theta-never.h5 --quiet");
  CHECK(o.status == 2);
  CHECK(o.output.find("--theta-of") != std::string::npos);
  CHECK(o.output.find("cannot be targeted") != std::string::npos);
  CHECK(o.output.find("allowed: T_total, T_bed, N_c, dI, P") != std::string::npos);
}

TEST_CASE("closure refuses a level that measures no closure fields, before any run", "[cli][errors]") {
  const Outcome o = run_vgas("closure --levels dsmc --out /tmp/vgas-cli-closure-never --quiet");
  CHECK(o.status == 2);
  CHECK(o.output.find("--levels") != std::string::npos);
  CHECK(o.output.find("dsmc does not measure the closure fields") != std::string::npos);
  CHECK(o.output.find("allowed: particles") != std::string::npos);
}
