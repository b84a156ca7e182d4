#include "hydro/settings.hpp"

#include <fmt/format.h>

#include "core/scene/table_reader.hpp"
#include "hydro/model_error.hpp"

namespace vgas::hydro {

namespace {

constexpr const char* section = "hydro";

Settings read(TableReader& t) {
  Settings h;
  h.cells = t.integer("cells", h.cells, 10, 1000000);
  h.grading = t.number("grading", h.grading, 1, 1e6, false, false, "grading >= 1");
  h.tolerance = t.number("tolerance", h.tolerance, 0, 1e-2, true, false, "0 < tolerance <= 1e-2");
  h.sonine = t.boolean("sonine", h.sonine);
  h.bottom = t.word("bottom", "mean", {"mean", "lowest"}) == "lowest" ? Settings::Bottom::lowest
                                                                         : Settings::Bottom::mean;
  const std::string model = t.word("model", "auto", {"auto", "steady", "cycle", "anisotropic"});
  h.model = model == "steady"        ? Settings::Model::steady
            : model == "cycle"       ? Settings::Model::cycle
            : model == "anisotropic" ? Settings::Model::anisotropic
                                     : Settings::Model::automatic;
  h.time_tolerance = t.number("time_tolerance", h.time_tolerance, 0, 1e-2, true, false, "0 < time_tolerance <= 1e-2");
  h.periodic_tolerance =
      t.number("periodic_tolerance", h.periodic_tolerance, 0, 1e-1, true, false, "0 < periodic_tolerance <= 0.1");
  h.wall_temperature = t.word("wall_temperature", "normal", {"normal", "isotropic"}) == "isotropic"
                           ? Settings::WallTemperature::isotropic
                           : Settings::WallTemperature::normal;
  if (auto c = t.sub("closure_scale")) {
    Settings::ClosureScale& k = h.closure_scale;
    for (auto [key, value] : {std::pair{"pressure", &k.pressure}, std::pair{"viscosity", &k.viscosity},
                              std::pair{"heat_flux", &k.heat_flux}, std::pair{"cooling", &k.cooling},
                              std::pair{"piston_loss", &k.piston_loss}, std::pair{"lid_loss", &k.lid_loss}})
      *value = c->number(key, 1.0, 0, 100, true, false, "0 < factor <= 100");
    c->reject_unknown({"pressure", "viscosity", "heat_flux", "cooling", "piston_loss", "lid_loss"});
  }
  t.reject_unknown({"cells", "grading", "tolerance", "sonine", "bottom", "model", "time_tolerance",
                     "periodic_tolerance", "wall_temperature", "closure_scale"});
  return h;
}

}  // namespace

const Settings& settings(const Scene& scene) { return scene.level_sections.value_or_default<Settings>(section); }
Settings& settings(Scene& scene) { return scene.level_sections.value<Settings>(section); }

bool resolves_cycle(const Scene& scene) {
  const Settings& h = settings(scene);
  if (h.model != Settings::Model::automatic) return h.model != Settings::Model::steady;
  return scene.piston.stroke > 0.2 * (scene.lid_gap() - scene.bed_height());
}

bool anisotropic(const Scene& scene) { return settings(scene).model == Settings::Model::anisotropic; }

SceneSection settings_section() {
  return {section, [](TableReader& t, const Scene&) { return std::any(read(t)); },
          [](const Scene& s) {
            std::string model = !resolves_cycle(s) ? "steady (time-averaged)"
                                : anisotropic(s)   ? "cycle-resolved, anisotropic (T_z and T_x apart)"
                                                   : "cycle-resolved (moving piston)";
            // Why auto chose it (docs/hydro.md, "Which model"): the stroke against the free space.
            if (settings(s).model == Settings::Model::automatic)
              model += fmt::format(", chosen by hydro.model = \"auto\": the stroke A = {:g} m is {} 0.2 (h - h0) = {:g} m{}",
                                   s.piston.stroke, resolves_cycle(s) ? "above" : "not above",
                                   0.2 * (s.lid_gap() - s.bed_height()),
                                   resolves_cycle(s) ? "; the anisotropic model is never chosen (farther from the particles than "
                                                       "the cycle model in each of the 21 studied scenes where both reach a "
                                                       "periodic state, of 24)"
                                                     : "");
            std::vector<SceneLine> lines{
                {"continuum model", model},
                {"continuum model error", resolves_cycle(s) ? measured_model_error(s) : "not measured against the particles"}};
            if (resolves_cycle(s) && !anisotropic(s))
              lines.push_back({"continuum walls", settings(s).wall_temperature == Settings::WallTemperature::isotropic
                                                      ? "at the cell's T (hydro.wall_temperature = \"isotropic\")"
                                                      : "at the normal temperature T_z the Navier-Stokes stress implies "
                                                        "(hydro.wall_temperature = \"normal\"; docs/hydro.md)"});
            return lines;
          }};
}

}  // namespace vgas::hydro
