// Options refused before any run (exit 2), naming the option and what is allowed: `vgas accuracy
// --observables`, `scan --theta-error/--theta-of`, `closure --levels`; and `vgas accuracy` on a
// scene without what an observable needs still gets its other figures.
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/support/cli_run.hpp"
#include "tests/support/read_text.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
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
  const Outcome o = run_vgas("closure --levels particles,hydro --out /tmp/vgas-cli-closure-never --quiet");
  CHECK(o.status == 2);
  CHECK(o.output.find("--levels") != std::string::npos);
  CHECK(o.output.find("hydro does not measure the closure fields") != std::string::npos);
  CHECK(o.output.find("allowed: particles, dsmc") != std::string::npos);
}

// Both counting levels: each gets its section of the report and its map; the exact level's keeps the
// plain name.
TEST_CASE("closure with the particle and DSMC levels reports and maps each", "[cli]") {
  vgas_test::TempDir dir("closure_two_levels");
  const Outcome o = run_vgas("closure --levels particles,dsmc --set run.cycles=20 --set run.transient=5 --out '" +
                             dir.path.string() + "' --quiet");
  INFO(o.output);
  CHECK(o.status == 0);
  const std::string md = vgas_test::read_text(dir / "closure.md");
  CHECK(md.find("## particles against the continuum model") != std::string::npos);
  CHECK(md.find("## dsmc against the continuum model") != std::string::npos);
  CHECK(fs::exists(dir / "closure_stress_zz_map.png"));
  CHECK(fs::exists(dir / "closure_stress_zz_map_dsmc.png"));
  CHECK(vgas_test::read_text(dir / "closure_stress_zz_map.gp").find("(particles)") != std::string::npos);
}

// A scene that measures no profiles (Fig. 3b's) gives "profile" no finite error: its figure is not
// drawn, the table says so, and the command still succeeds (gnuplot failed on the empty plot, and
// the command exited 1 after all its runs).
TEST_CASE("accuracy on a scene without profiles draws P, skips the profile figure and exits 0", "[cli]") {
  vgas_test::TempDir dir("accuracy_no_profiles");
  const Outcome o = run_vgas("accuracy data/scenes/fig3b.toml --levels particles --observables P,profile "
                             "--set grains.layers=0.5 --out '" + dir.path.string() + "' --quiet");
  INFO(o.output);
  CHECK(o.status == 0);
  CHECK(fs::exists(dir / "accuracy_P.png"));
  CHECK_FALSE(fs::exists(dir / "accuracy_profile.png"));
  CHECK(vgas_test::read_text(dir / "accuracy.md").find("No figure for profile") != std::string::npos);
  // Beside each rung's own error, its distance to the reference run (issue 28: a precise level
  // is not an accurate one), on the same decades.
  const std::string script = vgas_test::read_text(dir / "accuracy_P.gp");
  CHECK(script.find("against the reference") != std::string::npos);
  CHECK(script.find("using 1:4") != std::string::npos);
  CHECK(vgas_test::read_text(dir / "accuracy_P.dat").find("error_to_reference") != std::string::npos);
}
