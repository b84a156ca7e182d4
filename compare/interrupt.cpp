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
}  // namespace

InterruptGuard::InterruptGuard() {
  signals_seen = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
bool InterruptGuard::fired() const { return signals_seen.load() > 0; }
std::function<bool()> InterruptGuard::flag() const {
  return [] { return signals_seen.load() > 0; };
}

}  // namespace vgas::compare
