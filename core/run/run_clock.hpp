#pragma once
// A run's wall and CPU clocks (its cost, the speed diagnostics of the Result, the stopping rule's wall
// time), at both counting levels.
#include <chrono>
#include <ctime>

namespace vgas {

// CPU time of the calling thread (s).
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct RunClock {
  std::chrono::steady_clock::time_point wall_start{};
  double cpu_start = 0;
  void start() {
    wall_start = std::chrono::steady_clock::now();
    cpu_start = thread_cpu_seconds();
  }
  double wall_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); }
  double cpu_s() const { return thread_cpu_seconds() - cpu_start; }
};

}  // namespace vgas
