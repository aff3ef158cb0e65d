#include <sgfpt/io/interrupt.hpp>

#include <signal.h>
#include <time.h>

#include <cstring>

namespace sgfpt::io {
namespace {

Stop g_process;  // the handlers' (the CLI's)
std::atomic<long long> g_first_ns{0};  // CLOCK_MONOTONIC of the first signal
thread_local Stop* t_stop = nullptr;  // a StopScope's, on this thread

long long monotonic_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe
  return static_cast<long long>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

extern "C" void on_signal(int sig) {
  if (g_process.flag.load()) {
    // A second Ctrl-C, a second later or more, stops now, the default way. Repeats within the
    // second (`timeout` signals the process and then its group) and further SIGTERMs are the
    // same request: the clean stop goes on.
    if (sig == SIGINT && monotonic_ns() - g_first_ns.load() >= 1'000'000'000LL) {
      ::signal(sig, SIG_DFL);
      ::raise(sig);
    }
    return;
  }
  g_first_ns.store(monotonic_ns());
  g_process.request(sig);
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // file writes go on; the work loop polls the flag
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

Stop& current_stop() { return t_stop ? *t_stop : g_process; }

StopScope::StopScope(Stop* stop) : previous_(t_stop) { t_stop = stop; }

StopScope::~StopScope() { t_stop = previous_; }

const std::atomic<bool>* interrupt_flag() { return &current_stop().flag; }

int interrupt_signal() { return current_stop().signal.load(); }

void simulate_interrupt(int signal) { g_process.request(signal); }

void throw_if_interrupted(std::string_view what) {
  const Stop& stop = current_stop();
  if (!stop.flag.load(std::memory_order_relaxed)) return;
  const int sig = stop.signal.load();
  const char* name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
  std::string message = std::string("interrupted by ") + name;
  if (!what.empty()) message.append(": ").append(what);
  throw Interrupted(sig, message);
}

}  // namespace sgfpt::io
