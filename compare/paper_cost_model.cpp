#include "compare/paper_cost_model.hpp"

#include <fmt/format.h>
#include <gsl/gsl_interp2d.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "compare/levels.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {

std::string cost_model_path() {
  if (const char* env = std::getenv("VGAS_DATA")) return std::string(env) + "/paper_cost.toml";
  return std::string(VGAS_SOURCE_DIR) + "/data/paper_cost.toml";
}

double interpolate_cost(const CostTable& t, double layers, double frequency) {
  const std::size_t nx = t.layers.size(), ny = t.frequencies.size();
  std::vector<double> x(nx), z(nx * ny);
  for (std::size_t i = 0; i < nx; ++i) x[i] = std::log(t.layers[i]);
  // GSL's grid is z[j * nx + i] at (x_i, y_j).
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j) z[j * nx + i] = std::log(t.cpu[i][j]);
  const double xi = std::clamp(std::log(layers), x.front(), x.back());
  const double yi = std::clamp(frequency, t.frequencies.front(), t.frequencies.back());
  std::unique_ptr<gsl_interp2d, decltype(&gsl_interp2d_free)> interp(gsl_interp2d_alloc(gsl_interp2d_bilinear, nx, ny),
                                                                    gsl_interp2d_free);
  gsl_interp2d_init(interp.get(), x.data(), t.frequencies.data(), z.data(), nx, ny);
  return std::exp(gsl_interp2d_eval(interp.get(), x.data(), t.frequencies.data(), z.data(), xi, yi, nullptr, nullptr));
}

namespace {

std::vector<double> numbers(const toml::array* a, const std::string& file, const std::string& key) {
  std::vector<double> out;
  if (!a) throw InputError(file, key, "missing; allowed: an array of numbers");
  for (const toml::node& v : *a) {
    const auto x = v.value<double>();
    if (!x || !(*x > 0)) throw InputError(file, key, "allowed: positive numbers");
    out.push_back(*x);
  }
  return out;
}

}  // namespace

PaperCostModel PaperCostModel::load(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, "", std::string(e.description()), static_cast<int>(e.source().begin.line));
  }
  PaperCostModel m;
  m.measured_ = root["measured"].value_or(std::string());
  const toml::array* tables = root["cost"].as_array();
  if (!tables || tables->empty()) throw InputError(path, "cost", "missing; allowed: an array of [[cost]] tables");
  for (std::size_t k = 0; k < tables->size(); ++k) {
    const toml::table* t = tables->get(k)->as_table();
    const std::string key = fmt::format("cost[{}]", k);
    if (!t) throw InputError(path, key, "allowed: a table");
    const auto scene = (*t)["scene"].value<std::string>();
    const auto level = (*t)["level"].value<std::string>();
    if (!scene || !level) throw InputError(path, key + ".scene/level", "missing; allowed: strings");
    CostTable c;
    c.layers = numbers((*t)["layers"].as_array(), path, key + ".layers");
    c.frequencies = numbers((*t)["frequencies"].as_array(), path, key + ".frequencies");
    if (c.layers.size() < 2 || c.frequencies.size() < 2 || !std::is_sorted(c.layers.begin(), c.layers.end()) ||
        !std::is_sorted(c.frequencies.begin(), c.frequencies.end()))
      throw InputError(path, key + ".layers/frequencies", "allowed: two or more ascending values each");
    const toml::array* rows = (*t)["cpu"].as_array();
    if (!rows || rows->size() != c.layers.size())
      throw InputError(path, key + ".cpu", fmt::format("allowed: {} rows, one per layer", c.layers.size()));
    for (std::size_t i = 0; i < rows->size(); ++i) {
      c.cpu.push_back(numbers(rows->get(i)->as_array(), path, fmt::format("{}.cpu[{}]", key, i)));
      if (c.cpu.back().size() != c.frequencies.size())
        throw InputError(path, fmt::format("{}.cpu[{}]", key, i), fmt::format("allowed: {} values, one per frequency", c.frequencies.size()));
    }
    m.tables_[{*scene, *level}] = std::move(c);
  }
  return m;
}

double PaperCostModel::point_cpu(const std::string& scene_file, const std::string& level, const Scene& scene) const {
  auto it = tables_.find({scene_file, level});
  if (it == tables_.end()) it = tables_.find({"fig2b.toml", level});
  if (it == tables_.end()) throw InputError(cost_model_path(), "cost", "no table for level \"" + level + "\"");
  const double unit = interpolate_cost(it->second, scene.grains.layers, scene.piston.frequency);
  const LevelDescriptor* d = find_level(level);
  if (d && !d->stochastic) return unit;  // the continuum level: per periodic solve, whatever run.cycles says
  return unit * scene.disk_count() * (scene.run.cycles + scene.run.transient);
}

}  // namespace vgas::compare
