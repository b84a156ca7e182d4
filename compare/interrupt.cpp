#include "compare/interrupt.hpp"

#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace vgas::compare {
namespace {
// A signal handler can only reach static storage: the one global state of vgas, by necessity.
std::atomic<int> first_signal{0};
std::atomic<long long> first_signal_ns{0};
std::atomic<int> signal_count{0};
int guard_depth = 0;  // guards are made by the main thread only
struct sigaction previous_int, previous_term;

long long monotonic_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void say(const char* text) { (void)!::write(STDERR_FILENO, text, std::strlen(text)); }

extern "C" void on_signal(int sig) {
  const long long now = monotonic_ns();
  ++signal_count;
  int none = 0;
  if (first_signal.compare_exchange_strong(none, sig)) {
    first_signal_ns = now;
    say(sig == SIGINT ? "\nvgas: SIGINT: stopping; what is finished is kept (another signal after 1 s kills)\n"
                      : "\nvgas: SIGTERM: stopping; what is finished is kept (another signal after 1 s kills)\n");
    return;
  }
  if (now - first_signal_ns.load() < 1000000000LL) return;  // the same interrupt, signalled again
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigaction(sig, &dfl, nullptr);
  raise(sig);
}
}  // namespace

InterruptGuard::InterruptGuard() {
  if (guard_depth++ > 0) return;
  first_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);  // one handler at a time: SIGTERM never interrupts the SIGINT one
  sigaddset(&sa.sa_mask, SIGTERM);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, &previous_int);
  sigaction(SIGTERM, &sa, &previous_term);
}
InterruptGuard::~InterruptGuard() {
  if (--guard_depth > 0) return;
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}
bool InterruptGuard::fired() const { return interrupt_requested(); }
std::function<bool()> InterruptGuard::flag() const {
  return [] { return first_signal.load() != 0; };
}
void flag_interrupted(Result& r) {
  r.complete = false;
  r.messages["interrupted"] = "stopped by SIGINT or SIGTERM; what was measured until then is kept";
}

bool interrupt_requested() { return first_signal.load() != 0; }
int signals_received() { return signal_count.load(); }
const char* interrupt_signal_name() {
  const int s = first_signal.load();
  return s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "";
}

}  // namespace vgas::compare
