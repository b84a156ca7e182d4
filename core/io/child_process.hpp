#pragma once
// Child programs (gnuplot, LAMMPS) run from an argument vector, never through a shell (issue 29:
// a scene file named `a'.system('touch PWNED').'.toml` ran its command through the shell and
// gnuplot). No word of `argv` is ever parsed by anything but the program itself.
#include <functional>
#include <string>
#include <vector>

namespace vgas {

struct ChildOutcome {
  bool started = false;      // false: the program could not be started (`error` says why)
  bool interrupted = false;  // `cancelled` said stop: the child was terminated and waited for
  int exit_code = -1;        // when it exited by itself
  int signal = 0;            // when a signal ended it
  std::string error;
  bool succeeded() const { return started && !interrupted && signal == 0 && exit_code == 0; }
  std::string describe() const;  // "exit code 1", "killed by signal 9", "could not start: ..."
};

// Runs argv[0] (looked up in PATH) with argv, standard input from /dev/null, standard output and
// error into `log_path` (replaced; a symbolic link there is refused, not followed). While it runs,
// `cancelled` is asked every few milliseconds: when it says stop, the child gets SIGTERM (SIGKILL
// two seconds later) and is waited for, so no child outlives an interrupted vgas. A non-empty
// `working_dir` is the child's current folder (the log is opened before the change).
ChildOutcome run_child(const std::vector<std::string>& argv, const std::string& log_path,
                       const std::function<bool()>& cancelled = {}, const std::string& working_dir = {});

}  // namespace vgas
