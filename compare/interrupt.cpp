#include "compare/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace vgas::compare {
namespace {
// A signal handler can only reach static storage: the one global of vgas, by necessity.
std::atomic<int> signals_seen{0};
extern "C" void on_signal(int sig) {
  if (signals_seen.fetch_add(1) > 0) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

struct sigaction handler_of(int sig) {
  struct sigaction old {};
  sigaction(sig, nullptr, &old);
  return old;
}
}  // namespace

// The handlers found are put back when the guard goes: SIG_DFL in the CLI, the interpreter's own
// in the Python module (which must keep turning Ctrl-C into KeyboardInterrupt after a run).
InterruptGuard::InterruptGuard() : previous_int_(handler_of(SIGINT)), previous_term_(handler_of(SIGTERM)) {
  signals_seen = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}
void flag_interrupted(Result& r) {
  r.complete = false;
  r.messages["interrupted"] = "stopped by SIGINT or SIGTERM; what was measured until then is kept";
}

bool InterruptGuard::fired() const { return signals_seen.load() > 0; }
std::function<bool()> InterruptGuard::flag() const {
  return [] { return signals_seen.load() > 0; };
}

}  // namespace vgas::compare
