#include "dsmc/settings.hpp"

#include "core/scene/table_reader.hpp"
#include "dsmc/cell_columns.hpp"

namespace vgas::dsmc {

namespace {

constexpr const char* section = "dsmc";

Settings read(TableReader& t) {
  Settings d;
  d.sim_per_real = t.number("sim_per_real", d.sim_per_real, 1, 1e6, false, false, "sim_per_real >= 1");
  d.cell_per_mfp = t.number("cell_per_mfp", d.cell_per_mfp, 0, 100, true, false, "0 < cell_per_mfp <= 100");
  d.dt_per_collision = t.number("dt_per_collision", d.dt_per_collision, 0, 10, true, false, "0 < dt_per_collision <= 10");
  d.steps_per_period = t.integer("steps_per_period", d.steps_per_period, 10, 10000000);
  d.min_per_cell = t.integer("min_per_cell", d.min_per_cell, fewest_per_cell, 1000000);
  d.cells_x = t.integer("cells_x", d.cells_x, 0, 100000);
  t.reject_unknown({"sim_per_real", "cell_per_mfp", "dt_per_collision", "steps_per_period", "min_per_cell", "cells_x"});
  return d;
}

}  // namespace

const Settings& settings(const Scene& scene) { return scene.level_sections.value_or_default<Settings>(section); }
Settings& settings(Scene& scene) { return scene.level_sections.value<Settings>(section); }

SceneSection settings_section() {
  return {section, [](TableReader& t, const Scene&) { return std::any(read(t)); },
          [](const Scene& s) {
            std::vector<SceneLine> lines{{"DSMC cells", cell_columns(s).why}};
            if (const std::string w = unresolved_contrast_warning(s); !w.empty()) lines.push_back({"DSMC clustering", w});
            return lines;
          }};
}

}  // namespace vgas::dsmc
