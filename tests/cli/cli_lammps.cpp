// `vgas bench lammps` (issue 16, bench/lammps/): the generated input is one LAMMPS accepts (run
// for a few hundred steps when LAMMPS is installed), and scenes LAMMPS cannot describe alike are
// refused naming the key.
#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

#include "tests/support/cli_run.hpp"
#include "tests/support/temp_dir.hpp"

using Catch::Matchers::Contains;
using cli_test::run_vgas;
using cli_test::shell;

TEST_CASE("bench lammps writes an input LAMMPS accepts", "[cli][lammps]") {
  vgas_test::TempDir dir("lammps_input");
  const auto gen = run_vgas("bench lammps bench/lammps/sine.toml --set grains.layers=3 --input-only --out " + dir.path.string());
  INFO(gen.output);
  REQUIRE(gen.status == 0);
  std::ifstream in(dir / "in.vgas");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  CHECK_THAT(text, Contains("dimension 2"));
  CHECK_THAT(text, Contains("pair_style granular"));
  // wiggle moves a wall over [y0, y0 + 2 amplitude]: from the piston's lowest position, amplitude
  // stroke / 2, period 1/f
  CHECK_THAT(text, Contains("yplane -0.0125 NULL wiggle y 0.0125 0.05"));
  CHECK_THAT(text, Contains("fix flat all enforce2d"));
  CHECK(text.find("create_atoms 1 single") != std::string::npos);

  const auto lmp = shell("command -v lmp || command -v lmp_serial");
  if (lmp.status != 0) {
    WARN("LAMMPS not installed (apt-get install lammps): the input was not run");
    return;
  }
  std::string exe = lmp.output;
  while (!exe.empty() && exe.back() == '\n') exe.pop_back();
  const auto run = shell("cd '" + dir.path.string() + "' && timeout 300 '" + exe +
                         "' -var transient_steps 200 -var measured_steps 200 -in in.vgas -screen none -log log.lammps; "
                         "echo status=$?; grep -E 'ERROR|Loop time' log.lammps");
  INFO(run.output);
  CHECK_THAT(run.output, Contains("status=0"));
  CHECK_THAT(run.output, Contains("Loop time"));
  CHECK_THAT(run.output, !Contains("ERROR"));
}

TEST_CASE("bench lammps refuses scenes LAMMPS cannot describe alike", "[cli][lammps]") {
  vgas_test::TempDir dir("lammps_refused");
  const auto rv = run_vgas("bench lammps data/scenes/default.toml --input-only --out " + dir.path.string());
  CHECK(rv.status == 2);
  CHECK_THAT(rv.output, Contains("restitution.law"));
  const auto wave = run_vgas("bench lammps bench/lammps/sine.toml --set piston.waveform=parabolic --input-only --out " + dir.path.string());
  CHECK(wave.status == 2);
  CHECK_THAT(wave.output, Contains("piston.waveform"));
  const auto none = run_vgas("bench lammps");
  CHECK(none.status == 2);
  CHECK_THAT(none.output, Contains("SCENE"));
}
