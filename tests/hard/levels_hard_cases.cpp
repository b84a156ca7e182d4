// The hard cases of data/scenes/hard/ at every level: a run ends (complete, or stopped with a
// message saying why), never hangs, and never reports NaN, negative temperatures or pressures.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "compare/levels.hpp"
#include "core/errors.hpp"
#include "core/scene_io.hpp"

using namespace vgas;

TEST_CASE("hard cases end cleanly at every level", "[hard][levels][slow]") {
  const std::vector<std::string> scenes{"dense_cluster", "inelastic_collapse", "near_zero_temperature", "extreme_driving"};
  for (const std::string level : {"particles", "dsmc", "hydro"})
    for (const std::string& name : scenes) {
      DYNAMIC_SECTION(level << " on " << name) {
        // A wall-time cap turns a hang into a stopped run; the cap itself must be honoured.
        const Scene s = load_scene("data/scenes/hard/" + name + ".toml", {"run.wall_time=10"});
        Progress quiet;
        const auto start = std::chrono::steady_clock::now();
        Result r;
        try {
          r = compare::solver_for(level)(s, RunControl{}, quiet);
        } catch (const RuntimeFailure& e) {
          // A level may refuse a case it cannot do, but must say what failed.
          INFO(level << " on " << name << " failed: " << e.what());
          CHECK(std::string(e.what()).size() > 10);
          continue;
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        CHECK(wall < 30);
        if (!r.complete) {
          INFO("stopped without saying why");
          CHECK(r.messages.count("stopped"));
        }
        // An incomplete run may have nothing measured (NaN); a complete one has every value, except
        // the mean lid impulse when nobody reached the lid (0/0).
        if (r.complete)
          for (auto& [k, e] : r.observables) {
            if (k == "dI" && r.get("N_c").value == 0) continue;
            INFO(k << " = " << e.value);
            CHECK(!std::isnan(e.value));
          }
        for (auto name_t : {"T_total", "T_bed", "P"})
          if (r.get(name_t).known()) {
            INFO(name_t);
            CHECK(r.get(name_t).value >= 0);
          }
      }
    }
}
