// The overlay figures of `vgas paper`: the levels in one figure (P(n) per frequency, θ(n) per
// observable, the Fig. 3 profiles), each with its data file holding every level.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compare/gnuplot.hpp"
#include "compare/levels.hpp"
#include "compare/paper_overlays.hpp"
#include "core/io/scene_io.hpp"
#include "tests/support/read_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace vgas;
using namespace vgas::compare;
namespace fs = std::filesystem;

namespace {

ScanData three_levels() {
  ScanData s;
  for (auto level : {"particles", "dsmc", "hydro"})
    for (double f : {10.0, 20.0, 30.0})
      for (double n : {0.5, 1.0, 2.0}) {
        Result r;
        r.level = level;
        r.scene = default_scene({fmt::format("grains.layers={}", n), fmt::format("piston.frequency={}", f)}, compare::scene_sections());
        r.observables["P"] = Estimate{n * f / 100, 0.01};
        ProfileSet p;
        p.z = {0.0, 0.01, 0.02};
        p.field["n"] = {1e4, 2e4, 4e4};
        p.field["T"] = {3e-6, 2e-6, 1e-6};
        p.phase_lo = 0, p.phase_hi = 0.1;
        r.profiles = {p};
        s.points[fmt::format("{}/n={},f={}", level, n, f)] = r;
      }
  for (auto level : {"particles", "hydro"})
    for (double n : {0.5, 1.0, 2.0})
      for (auto obs : {"T_total", "N_c", "dI", "P"}) {
        ExponentFit f;
        f.level = level, f.layers = n, f.observable = obs;
        f.fit.theta = 2 - 0.3 * n, f.fit.theta_stderr = 0.05, f.fit.is_power_law = true, f.fit.points = 3;
        s.fits.push_back(f);
      }
  return s;
}

// Whether gnuplot draws at all here: the overlays are then required to draw.
bool gnuplot_draws(const fs::path& dir) { return render_figure((dir / "probe").string(), "plot x\n"); }

}  // namespace

TEST_CASE("paper overlays: the three levels in one P(n), θ(n) and profile figure", "[compare][paper][figures]") {
  vgas_test::TempDir dir("overlays");
  const ScanData s = three_levels();
  const std::string p = draw_pressure_overlay(s, dir / "scan", "scan");
  const std::string t = draw_exponent_overlay(s, dir / "scan", "scan");
  const std::string q = draw_profile_overlay({{"fig3a", s}, {"fig3b", s}}, dir.path.string());
  // The data always; the figures where gnuplot rendered them.
  const std::string data = vgas_test::read_text(dir / "scan_levels_P.dat");
  for (auto level : {"particles", "dsmc", "hydro"}) CHECK_THAT(data, Catch::Contains(fmt::format("f = 20 Hz, {}", level)));
  CHECK_THAT(vgas_test::read_text(dir / "scan_levels_theta.dat"), Catch::Contains("P, hydro"));
  CHECK_THAT(vgas_test::read_text(dir / "fig3_levels_profiles.dat"), Catch::Contains("fig3b dsmc T"));
  if (gnuplot_draws(dir.path))
    for (const std::string& png : {p, t, q}) {
      REQUIRE_FALSE(png.empty());
      CHECK(fs::file_size(png) > 0);
    }
  const std::string script = vgas_test::read_text(dir / "scan_levels_P.gp");
  CHECK_THAT(script, Catch::Contains("multiplot layout"));
}

TEST_CASE("paper overlays: one level draws no overlay", "[compare][paper][figures]") {
  vgas_test::TempDir dir("overlay_one");
  ScanData s;
  for (auto& [k, r] : three_levels().points)
    if (r.level == "particles") s.points[k] = r;
  CHECK(draw_pressure_overlay(s, dir / "scan", "scan").empty());
  CHECK(draw_exponent_overlay(s, dir / "scan", "scan").empty());
  CHECK_FALSE(fs::exists(dir / "scan_levels_P.dat"));
}

// The full paper run at quick and full resolution left resonance_g22.05_levels_theta.png undrawn:
// no level's P fit was a power law at any n (an empty panel), and a panel with one point had an
// empty x range.
TEST_CASE("paper overlays: θ(n) is drawn when a panel has one point or none", "[compare][paper][figures]") {
  vgas_test::TempDir dir("overlay_sparse");
  ScanData s = three_levels();
  for (ExponentFit& f : s.fits) {
    if (f.observable == "P") f.fit.is_power_law = false;                  // no point in the θ_P panel
    if (f.observable == "dI") f.fit.is_power_law = f.level == "hydro" && f.layers == 1.0;  // one point
  }
  const std::string t = draw_exponent_overlay(s, dir / "scan", "scan");
  const std::string script = vgas_test::read_text(dir / "scan_levels_theta.gp");
  CHECK_THAT(script, Catch::Contains("no power-law fit at any n"));
  CHECK_THAT(script, Catch::Contains("set xrange [0.425:2.075]"));
  if (gnuplot_draws(dir.path)) {
    REQUIRE_FALSE(t.empty());
    CHECK(fs::file_size(t) > 0);
    CHECK(fs::file_size(dir / "scan_levels_theta.svg") > 0);
  }
}
