// Scan figures never leave an empty PNG (issue 14: a one-n scan wrote a 0-byte theta(n) figure).
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>

#include "compare/gnuplot.hpp"
#include "compare/levels.hpp"
#include "compare/scan_outputs.hpp"
#include "core/io/scene_io.hpp"

using namespace vgas;
using namespace vgas::compare;
namespace fs = std::filesystem;

namespace {
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("vgas_figures_test_" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};
}  // namespace

TEST_CASE("a failed gnuplot leaves no PNG or SVG under the figure's name", "[compare][figures]") {
  TempDir dir;
  const std::string stem = (dir.path / "broken").string();
  CHECK_FALSE(render_figure(stem, "plot '" + (dir.path / "no_such.dat").string() + "' using 1:2"));
  CHECK_FALSE(fs::exists(stem + ".png"));
  CHECK_FALSE(fs::exists(stem + ".svg"));
  CHECK(fs::exists(stem + ".gp"));  // kept to redraw
}

TEST_CASE("a one-point scan draws P(n) and no empty theta(n) figure", "[compare][figures]") {
  TempDir dir;
  Result r;
  r.level = "particles";
  r.scene = default_scene({}, compare::scene_sections());
  r.observables["P"] = Estimate{0.4, 0.01};
  const std::string stem = (dir.path / "one").string();
  const ScanFigures out = draw_scan_figures({{"particles/n=2,f=20", r}}, {}, stem, "one point");
  CHECK_FALSE(fs::exists(stem + "_particles_theta.png"));
  for (auto& f : out.files) CHECK(f.find("theta") == std::string::npos);
  if (out.rendered) {  // gnuplot present
    REQUIRE(fs::exists(stem + "_particles_P.png"));
    CHECK(fs::file_size(stem + "_particles_P.png") > 0);
  }
}
