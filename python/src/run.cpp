// vgas._vgas.run: one level on one scene, as `vgas run` runs it (the registered level's solve, a
// RunControl, the CLI's cancellation), with the GIL released while the level runs.
#include <optional>

#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "core/run/solver.hpp"
#include "core/scene/errors.hpp"
#include "python/src/bindings.hpp"

namespace vgas::python {

bool run_interruptibly(const std::function<void(const std::function<bool()>&)>& work) {
  py::module_ threading = py::module_::import("threading");
  const py::object main_ident = threading.attr("main_thread")().attr("ident");
  const bool main_thread = main_ident.equal(threading.attr("get_ident")());
  std::optional<compare::InterruptGuard> guard;
  if (main_thread) guard.emplace();
  const std::function<bool()> cancelled = guard ? guard->flag() : std::function<bool()>{};
  {
    py::gil_scoped_release release;
    work(cancelled);
  }
  return guard && guard->fired();
}

namespace {

// The Result and whether SIGINT/SIGTERM stopped it (then flagged as the CLI flags it).
py::tuple run(const Scene& scene, const std::string& level, int threads, std::optional<double> wall_time, bool progress) {
  const SolveFunction solve = compare::solver_for(level);  // InputError naming --level for an unknown name
  if (threads < 1) throw InputError("vgas.run", "threads", "is " + std::to_string(threads) + "; allowed: threads >= 1");
  if (wall_time && !(*wall_time > 0))
    throw InputError("vgas.run", "wall_time", "is not positive; allowed: wall_time > 0 (s) or None");
  RunControl control;
  control.threads = threads;
  control.wall_time = wall_time;
  Result result;
  const bool interrupted = run_interruptibly([&](const std::function<bool()>& cancelled) {
    control.cancelled = cancelled;
    Progress bar = Progress::for_stderr(!progress, level);
    result = solve(scene, control, bar);
    bar.finish();
  });
  if (interrupted) compare::flag_interrupted(result);
  return py::make_tuple(std::move(result), interrupted);
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("scene"), py::arg("level") = "particles", py::arg("threads") = 1,
        py::arg("wall_time") = std::nullopt, py::arg("progress") = false);
}

}  // namespace vgas::python
