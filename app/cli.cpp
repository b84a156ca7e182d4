#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <thread>

#include "app/build_info.hpp"  // generated at every build (app/CMakeLists.txt)
#include "app/command.hpp"
#include "compare/scan_mpi.hpp"
#include "core/scene/errors.hpp"

namespace vgas::cli {
namespace {

// An option given with an empty value (`--out ''`) is refused, not taken for "not given" (issue
// 29: `run --out ''` wrote nothing with exit 0, `scan --out ''` ran every point, then failed).
void refuse_empty_values(const CLI::App& command) {
  for (const CLI::Option* option : command.get_options())
    if (option->count() > 0 && option->get_expected_min() > 0)
      for (const std::string& value : option->results())
        if (value.empty()) throw InputError("command line", option->get_name(), "is empty; allowed: a value");
}

// `vgas frobnicate`: the word named, with the commands there are (CLI11 said only that a
// subcommand was required, or that the word was not expected).
void refuse_unknown_command(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word.front() == '-') {
      if (word == "--threads" || word == "-j") ++i;  // the only option before a command that takes a value
      continue;
    }
    std::string known;
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == word) return;
      known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    throw InputError("command line", "command", "'" + word + "' is not a vgas command; allowed: " + known);
  }
}

std::string version_text() {
  return fmt::format("vgas {}\n  git commit  {}{}\n  build type  {}\n  compiler    {}\n  MPI         {}\n",
                     build_info::version, build_info::git_commit, build_info::git_dirty, build_info::build_type,
                     build_info::compiler, compare::mpi_description());
}

// Scans default to the machine's cores, shared between the MPI ranks on it.
int default_threads() {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, compare::mpi_world().local_size));
}

// The options before a command (CLI11 also takes them after it: fallthrough).
struct GlobalOptions {
  bool quiet = false;
  int threads = 0;
  bool dry_run = false;

  void add_to(CLI::App& app) {
    app.add_flag("--quiet,-q", quiet, "no progress output");
    app.add_option("--threads,-j", threads, "threads for scans (default: all cores)")->check(CLI::Range(1, 4096));
    app.add_flag("--dry-run", dry_run, "check the command line, the scene and every output, then stop: nothing is run or written");
  }
  compare::CommonOptions common() const { return {threads > 0 ? threads : default_threads(), quiet, dry_run}; }
};

// The command CLI11 selected (it requires exactly one).
Command& selected_command(const CLI::App& app, const std::vector<std::unique_ptr<Command>>& commands) {
  const CLI::App* selected = app.get_subcommands().front();
  return **std::find_if(commands.begin(), commands.end(), [&](const auto& c) { return &c->subcommand() == selected; });
}

int execute(Command& command, const GlobalOptions& global) {
  refuse_empty_values(command.subcommand());
  if (compare::mpi_world().size > 1 && !command.spreads_over_mpi())
    throw InputError("mpirun", command.subcommand().get_name(),
                     "only `scan` and `paper` spread over MPI ranks; allowed: run it without mpirun");
  return command.execute(global.common());
}

}  // namespace

int run_vgas(int argc, char** argv) {
  CLI::App app{"vgas: strongly vibrated granular gases at three levels (particles, DSMC, hydrodynamics)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text, "version, git commit, build type and features (MPI)");
  app.fallthrough();  // --quiet and --threads also after the subcommand
  GlobalOptions global;
  global.add_to(app);
  const std::vector<std::unique_ptr<Command>> commands = register_commands(app);

  try {
    refuse_unknown_command(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const InputError& e) {
    fmt::print(stderr, "vgas: error: {}\n", e.what());
    return 2;
  }

  try {
    return execute(selected_command(app, commands), global);
  } catch (const InputError& e) {
    fmt::print(stderr, "vgas: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vgas: failed: {}\n", e.what());
    return 1;
  }
}

}  // namespace vgas::cli
