// The subcommands of `vgas`, in the order of `vgas --help`. A new command is a file
// app/commands/<name>.cpp that defines its factory, and two lines here: the factory's declaration
// and its place in the list (docs/architecture.md, "How to add a subcommand").
#include "app/command.hpp"

namespace vgas::cli {

std::unique_ptr<Command> make_check_command(CLI::App& vgas);     // app/commands/check.cpp
std::unique_ptr<Command> make_run_command(CLI::App& vgas);       // app/commands/run.cpp
std::unique_ptr<Command> make_scan_command(CLI::App& vgas);      // app/commands/scan.cpp
std::unique_ptr<Command> make_compare_command(CLI::App& vgas);   // app/commands/compare.cpp
std::unique_ptr<Command> make_closure_command(CLI::App& vgas);   // app/commands/closure.cpp
std::unique_ptr<Command> make_paper_command(CLI::App& vgas);     // app/commands/paper.cpp
std::unique_ptr<Command> make_accuracy_command(CLI::App& vgas);  // app/commands/accuracy.cpp
std::unique_ptr<Command> make_bench_command(CLI::App& vgas);     // app/commands/bench.cpp
std::unique_ptr<Command> make_plot_command(CLI::App& vgas);      // app/commands/plot.cpp

std::vector<std::unique_ptr<Command>> register_commands(CLI::App& vgas) {
  using Factory = std::unique_ptr<Command> (*)(CLI::App&);
  const Factory factories[] = {
      make_check_command,
      make_run_command,
      make_scan_command,
      make_compare_command,
      make_closure_command,
      make_paper_command,
      make_accuracy_command,
      make_bench_command,
      make_plot_command,
  };
  std::vector<std::unique_ptr<Command>> commands;
  for (Factory make : factories) commands.push_back(make(vgas));
  return commands;
}

}  // namespace vgas::cli
