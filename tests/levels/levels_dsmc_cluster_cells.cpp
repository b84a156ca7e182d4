// DSMC cells as narrow as the clustering measure's columns resolve the r = 0.7 cluster of Fig. 3b
// (dsmc/cell_columns.hpp; docs/accuracy.md, "Cells as narrow as the measure's columns"): there P and
// T_bed agree with the exact particles, while the level's own 7 columns (cells 14 d wide) smear the
// cluster and P falls well below them. Criteria written before these seeds were run: agreement
// within 3 combined standard errors on 20 columns; on 7 columns P more than 3 below.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"

using namespace vgas;

namespace {

// Fig. 3b: n = 3, f = 30 Hz, r = 0.7, gravity, clustering measured; 120 cycles after 50.
std::string fig3b(const std::string& more) {
  return "[grains]\nlayers = 3\n[piston]\nfrequency = 30\n[gravity]\ng = 9.8\n[restitution]\nlaw = \"constant\"\nr = 0.7\n"
         "[tc]\ntime = 1e-5\n[measure]\nclustering = true\n[run]\ncycles = 120\ntransient = 50\nseed = 11\n" +
         more;
}

Result run_on_cells(const std::string& level, const std::string& text) {
  Progress quiet;
  const Result r = compare::solver_for(level)(parse_scene(text, "fig3b", {}, compare::scene_sections()), RunControl{}, quiet);
  REQUIRE(r.complete);
  return r;
}

double sigmas(const Estimate& a, const Estimate& b) { return (a.value - b.value) / std::hypot(a.stderr_, b.stderr_); }

}  // namespace

TEST_CASE("dsmc: cells that resolve the r = 0.7 cluster give the particles' P and T_bed, wider cells do not",
          "[dsmc][levels][slow]") {
  const Result exact = run_on_cells("particles", fig3b(""));
  const Result resolved = run_on_cells("dsmc", fig3b("[dsmc]\nsim_per_real = 12\n"));  // 3600 / (8 * 20): 20 columns
  const Result coarse = run_on_cells("dsmc", fig3b(""));                              // 1200 / (8 * 20): 7 columns
  REQUIRE(resolved.diagnostics.at("cell_columns") == 20);
  REQUIRE(coarse.diagnostics.at("cell_columns") == 7);
  CHECK_FALSE(resolved.messages.count("clustering"));
  CHECK(coarse.messages.count("clustering"));
  for (const char* X : {"P", "T_bed"}) {
    INFO(X << ": particles " << exact.get(X).value << " +- " << exact.get(X).stderr_ << ", DSMC on 20 columns "
           << resolved.get(X).value << " +- " << resolved.get(X).stderr_ << ", on 7 columns " << coarse.get(X).value
           << " +- " << coarse.get(X).stderr_);
    CHECK(std::abs(sigmas(resolved.get(X), exact.get(X))) < 3);
  }
  INFO("P on 7 columns: " << sigmas(coarse.get("P"), exact.get("P")) << " combined standard errors from the particles");
  CHECK(sigmas(coarse.get("P"), exact.get("P")) < -3);
}
