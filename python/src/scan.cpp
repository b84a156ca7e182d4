// vgas._vgas.scan: the scan of `vgas scan` (compare/scan_job.hpp: the same grid, seeds, store,
// resumption and theta(n) fits) into a scan file the CLI reads and resumes, and back.
#include "compare/commands.hpp"
#include "compare/scan_job.hpp"
#include "compare/scan_store.hpp"
#include "compare/theta_precision.hpp"
#include "core/io/output_file.hpp"
#include "core/scene/errors.hpp"
#include "core/scene/value_range.hpp"
#include "python/src/bindings.hpp"

namespace vgas::python {
namespace {

py::list fit_rows(const std::vector<compare::ExponentFit>& fits) {
  py::list out;
  for (const auto& f : fits)
    out.append(py::make_tuple(f.level, f.layers, f.observable, f.fit.theta, f.fit.theta_stderr, f.fit.max_log_residual,
                              f.fit.is_power_law));
  return out;
}

py::dict points(const std::map<std::string, Result>& results) {
  py::dict out;
  for (const auto& [key, r] : results) out[py::str(key)] = r;
  return out;
}

std::vector<Result> all_of(const std::map<std::string, Result>& results) {
  std::vector<Result> all;
  for (const auto& [k, r] : results) all.push_back(r);
  return all;
}

// The lists as the CLI's text ("0.5,1", "particles,dsmc"): the Python package joins them, so that
// they are checked by the CLI's parsers with the CLI's errors.
py::tuple scan(const Scene& scene, const std::string& layers, const std::string& freq, const std::string& levels, int threads,
               const std::string& out, std::optional<double> theta_error, const std::string& theta_of, bool progress) {
  compare::ScanOptions o;
  o.scene = scene;
  o.layers = parse_value_range(layers, "layers");
  o.frequencies = parse_value_range(freq, "freq");
  o.levels = compare::parse_level_list(levels);
  if (threads < 1) throw InputError("vgas.scan", "threads", "is " + std::to_string(threads) + "; allowed: threads >= 1");
  o.common.threads = threads;
  if (theta_error && !(*theta_error >= 1e-6 && *theta_error <= 10))
    throw InputError("vgas.scan", "theta_error", "is outside [1e-06, 10]; allowed: 1e-6 <= theta_error <= 10 or None");
  o.theta_error = theta_error;
  if (!theta_of.empty()) o.theta_of = compare::parse_theta_observables(theta_of);
  o.out = out;
  compare::validate_scan(o);  // the CLI's refusals of the grid, before the store takes the file
  check_output_path(out, "out", OutputFormat::hdf5);
  compare::ScanStore store(o.out, o.scene, compare::point_settings(o));
  compare::ScanOutcome outcome;
  const bool interrupted = run_interruptibly([&](const std::function<bool()>& cancelled) {
    Progress bar = Progress::for_stderr(!progress, "scan");
    outcome = compare::execute_scan_job(o, store, bar, cancelled);
  });
  py::dict summary;
  summary["requested"] = outcome.summary.requested;
  summary["skipped"] = outcome.summary.skipped;
  summary["ran"] = outcome.summary.ran;
  summary["incomplete"] = outcome.summary.incomplete;
  summary["failed"] = outcome.summary.failed;
  summary["failures"] = outcome.summary.failures;
  return py::make_tuple(points(store.results()), fit_rows(outcome.fits), summary, interrupted);
}

// A scan file's points and their fits (fitted again: the fits are a function of the points).
py::tuple read_scan(const std::string& path) {
  const auto results = compare::read_scan_points(path);
  return py::make_tuple(points(results), fit_rows(compare::fit_exponents(all_of(results))));
}

}  // namespace

void bind_scan(py::module_& m) {
  m.def("scan", &scan, py::arg("scene"), py::arg("layers"), py::arg("freq"), py::arg("levels"), py::arg("threads"),
        py::arg("out"), py::arg("theta_error") = std::nullopt, py::arg("theta_of") = "", py::arg("progress") = false);
  m.def("read_scan", &read_scan, py::arg("path"));
  m.def("exponent_observables", &compare::exponent_observables);
}

}  // namespace vgas::python
