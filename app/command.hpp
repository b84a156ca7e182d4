#pragma once
// A `vgas` subcommand as an object (docs/architecture.md, "How to add a subcommand"): its
// constructor adds the subcommand and its options to the CLI11 app, binding them to its own
// members; `execute` runs it once CLI11 has parsed the command line. The commands are made in
// app/command_registry.cpp, in the order of `vgas --help`.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "compare/commands.hpp"

namespace vgas::cli {

class Command {
 public:
  Command(const Command&) = delete;  // CLI11 holds pointers to the options' members
  Command& operator=(const Command&) = delete;
  virtual ~Command() = default;

  // The subcommand on the CLI11 app: CLI11 tells which one the command line selected.
  const CLI::App& subcommand() const { return *subcommand_; }

  // Runs the parsed command with the options before it (--quiet, --threads, --dry-run). Returns the
  // exit code: 0 done, 1 failed or incomplete; bad input throws InputError (exit 2).
  virtual int execute(const compare::CommonOptions& common) = 0;

  // Whether the command spreads its work over MPI ranks; the others are refused under mpirun.
  virtual bool spreads_over_mpi() const { return false; }

 protected:
  Command(CLI::App& vgas, const std::string& name, const std::string& description)
      : subcommand_(vgas.add_subcommand(name, description)) {}
  CLI::App& app() { return *subcommand_; }  // to add the command's options to

 private:
  CLI::App* subcommand_;
};

// Every subcommand, added to `vgas` in the order of its help (app/command_registry.cpp).
std::vector<std::unique_ptr<Command>> register_commands(CLI::App& vgas);

// `--dry-run`: every input and output checked, nothing run or written. Returns 0.
int dry_run_done(const std::string& command);

// The registered levels' names for help texts and defaults: "particles,dsmc,hydro" (a --levels
// default: every level) with (",", ","), "particles, dsmc or hydro" with (", ", " or ").
std::string joined_level_names(const std::string& separator, const std::string& last_separator);

}  // namespace vgas::cli
