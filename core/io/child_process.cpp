#include "core/io/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

extern char** environ;

namespace vgas {
namespace {

// The posix_spawn objects, destroyed on every path.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
};

}  // namespace

std::string ChildOutcome::describe() const {
  if (!started) return "could not start: " + error;
  if (interrupted) return "stopped by the interrupt";
  if (signal != 0) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit code " + std::to_string(exit_code);
}

ChildOutcome run_child(const std::vector<std::string>& argv, const std::string& log_path,
                       const std::function<bool()>& cancelled, const std::string& working_dir) {
  ChildOutcome out;
  if (argv.empty()) {
    out.error = "no program given";
    return out;
  }
  SpawnSetup setup;
  posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&setup.actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0666);
  posix_spawn_file_actions_adddup2(&setup.actions, STDOUT_FILENO, STDERR_FILENO);
  if (!working_dir.empty()) posix_spawn_file_actions_addchdir_np(&setup.actions, working_dir.c_str());
  // The child starts with the default handlers of the signals vgas catches, whatever vgas set.
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
  posix_spawnattr_setflags(&setup.attributes, POSIX_SPAWN_SETSIGDEF);

  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (const int err = posix_spawnp(&pid, args[0], &setup.actions, &setup.attributes, args.data(), environ); err != 0) {
    out.error = argv[0] + ": " + std::strerror(err);
    return out;
  }
  out.started = true;
  using clock = std::chrono::steady_clock;
  clock::time_point terminated_at{};
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      out.error = std::string("waitpid: ") + std::strerror(errno);
      out.started = false;
      return out;
    }
    if (!out.interrupted && cancelled && cancelled()) {
      out.interrupted = true;
      ::kill(pid, SIGTERM);
      terminated_at = clock::now();
    } else if (out.interrupted && clock::now() - terminated_at > std::chrono::seconds(2)) {
      ::kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
  // A Ctrl-C reaches the terminal's whole process group: gnuplot may have died of it before
  // `cancelled` was asked.
  if (!out.interrupted && cancelled && cancelled()) out.interrupted = true;
  return out;
}

}  // namespace vgas
