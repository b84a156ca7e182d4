#include "compare/scan_job.hpp"

#include <fmt/format.h>

#include "compare/levels.hpp"
#include "compare/theta_precision.hpp"
#include "core/errors.hpp"

namespace vgas::compare {

std::map<double, Scene> targeted_bases(const ScanOptions& o) {
  std::map<double, Scene> bases;
  if (!o.theta_error) return bases;
  if (o.frequencies.size() < 2)
    throw InputError("--theta-error", "theta-error", "needs two or more frequencies (--freq) to fit theta");
  std::vector<double> V;  // a point's scene does not depend on its level
  for (double f : o.frequencies) V.push_back(ScanPoint{{}, o.layers.front(), f}.scene(o.scene).piston_speed());
  const auto e = relative_errors_for_theta(V, *o.theta_error);
  for (std::size_t i = 0; i < o.frequencies.size(); ++i) {
    Scene s = o.scene;  // a point's scene is parsed again from the base's text and overrides
    std::string names;  // a TOML array, as the point's scene parses its overrides again
    for (auto& X : o.theta_of) names += (names.empty() ? "\"" : ", \"") + X + "\"";
    s.overrides.push_back(fmt::format("run.rel_error={:.6g}", e[i]));
    s.overrides.push_back(fmt::format("run.rel_error_of=[{}]", names));
    s.run.rel_error = e[i];
    s.run.rel_error_of = o.theta_of;
    bases[o.frequencies[i]] = s;
  }
  return bases;
}

std::vector<ScanTask> scan_tasks(const ScanOptions& o, const std::vector<ScanPoint>& points, const std::map<double, Scene>& bases,
                                 ScanStore* store) {
  std::vector<ScanTask> tasks;
  for (const ScanPoint& p : points) {
    const LevelDescriptor* level = find_level(p.level);
    const bool targeted = !bases.empty() && level && level->stochastic;
    tasks.push_back({targeted ? &bases.at(p.frequency) : &o.scene, store, p});
  }
  return tasks;
}

ScanOutcome execute_scan_job(const ScanOptions& o, ScanStore& store, Progress& progress, const std::function<bool()>& cancelled) {
  const auto points = scan_grid(o.levels, o.layers, o.frequencies);
  const std::map<double, Scene> bases = targeted_bases(o);
  ScanOutcome out;
  out.summary = bases.empty() ? execute_scan(o.scene, points, store, solver_for, o.common.threads, progress, cancelled)
                              : execute_tasks(scan_tasks(o, points, bases, &store), solver_for, o.common.threads, progress,
                                              cancelled);
  std::vector<Result> all;
  for (auto& [k, r] : store.results()) all.push_back(r);
  out.fits = fit_exponents(all);
  store.set_fits(out.fits);
  return out;
}

}  // namespace vgas::compare
