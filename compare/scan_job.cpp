#include "compare/scan_job.hpp"

#include <fmt/format.h>

#include "compare/levels.hpp"
#include "compare/theta_precision.hpp"
#include "core/run/memory_estimate.hpp"
#include "core/scene/errors.hpp"
#include "core/scene/value_range.hpp"

namespace vgas::compare {
namespace {

// Every point's scene is parsed before any work, and every level's refusals applied to it, so an
// impossible grid value is refused (exit 2) naming its option, not point by point after hours of
// others (issue 29: --layers 1e9 failed at run time with exit 1, blaming --set).
void validate_grid(const ScanOptions& o) {
  for (const char* scanned : {"grains.layers", "piston.frequency"})
    for (const std::string& s : o.scene.overrides)
      if (s.rfind(scanned, 0) == 0 && s.find_first_not_of(" \t", std::string(scanned).size()) == s.find('=', 0))
        throw InputError("--set", scanned, fmt::format("is what the scan's {} sets at each point; allowed: give the values "
                                                       "with {}, not --set",
                                                       std::string(scanned) == "grains.layers" ? "--layers" : "--freq",
                                                       std::string(scanned) == "grains.layers" ? "--layers" : "--freq"));
  const std::size_t points = o.layers.size() * o.frequencies.size() * o.levels.size();
  if (points > max_range_values)
    throw InputError("command line", "--layers/--freq",
                     fmt::format("the grid holds {} points ({} n x {} f x {} levels); allowed: at most {}", points,
                                 o.layers.size(), o.frequencies.size(), o.levels.size(), max_range_values));
  for (double n : o.layers)
    for (double f : o.frequencies) {
      Scene s;
      try {
        s = ScanPoint{{}, n, f}.scene(o.scene);
        for (const std::string& level : o.levels) {
          const LevelDescriptor& l = *find_level(level);
          if (l.refuse_unusable_laws) l.refuse_unusable_laws(s);
          l.refuse_if_too_large(s, physical_memory_bytes());
        }
      } catch (const InputError& e) {
        const bool layers = e.key() == "grains.layers", freq = e.key() == "piston.frequency";
        if (!layers && !freq) throw;
        throw InputError("command line", layers ? "--layers" : "--freq",
                         fmt::format("the point n = {:g}, f = {:g} Hz: {} {}", n, f, e.key(), e.problem()));
      }
    }
}

}  // namespace

void validate_scan(const ScanOptions& o) {
  if (o.theta_error && o.frequencies.size() < 2)
    throw InputError("--theta-error", "theta-error", "needs two or more frequencies (--freq) to fit theta");
  validate_grid(o);
}

// With --theta-error: one base scene per frequency, with the precision target its speed needs
// (a stochastic level's points only; a deterministic level, the continuum, takes no target).
std::map<double, Scene> targeted_bases(const ScanOptions& o) {
  std::map<double, Scene> bases;
  if (!o.theta_error) return bases;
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

// The text of the settings besides the scene that change a point, stored in the scan file and
// compared on resume (compare/scan_store.hpp).
std::string point_settings(const ScanOptions& o) {
  if (!o.theta_error) return "";
  return fmt::format("--theta-error {:.17g} --theta-of {}", *o.theta_error, fmt::join(o.theta_of, ","));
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
