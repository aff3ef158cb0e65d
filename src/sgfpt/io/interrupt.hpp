/// @file
/// SIGINT and SIGTERM: a flag that long work (a run, a suite, a study) polls once per control
/// cycle, so that it stops there, removes its temporary directories and exits 130 / 143.
///
/// The flag polled is the calling thread's stop: the process's, which the signal handlers set
/// (the CLI), unless a StopScope on the thread names another (one per call of the Python
/// package, so that one call's interrupt does not outlive it). Work handed to other threads
/// (the suite's OpenMP workers) takes its caller's stop with it.
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sgfpt::io {

/// A request to stop: the flag long work polls and the signal that asked for it.
struct Stop {
  std::atomic<bool> flag{false};  ///< set once a stop is requested; polled by the work
  std::atomic<int> signal{0};     ///< the signal that asked (SIGINT, SIGTERM), or 0
  /// As if `sig` had been received (0 clears). Async-signal-safe.
  void request(int sig) {
    signal.store(sig);
    flag.store(sig != 0);
  }
};

/// Installs the handlers (once, from main). A second SIGINT at least a second after the first
/// ends the process at once, the default way; other repeats are ignored.
void install_interrupt_handlers();

/// The stop this thread's work polls: the innermost StopScope's, else the process's.
Stop& current_stop();

/// Makes `stop` this thread's stop for the scope's lifetime (the previous one after it).
class StopScope {
 public:
  /// This thread polls `stop` from now on.
  explicit StopScope(Stop* stop);
  ~StopScope();  ///< Back to the stop this thread polled before.
  /// @{
  /// One scope, one place.
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;
  /// @}

 private:
  Stop* previous_;
};

/// The current stop's flag; null-free, always valid. The core's Simulation::run polls it.
const std::atomic<bool>* interrupt_flag();
/// The signal the current stop received (SIGINT, SIGTERM), or 0.
int interrupt_signal();
/// For tests: as if the process had received `signal` (0 clears).
void simulate_interrupt(int signal);

/// Thrown where work stops for a signal; the CLI prints it and exits 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  /// what: the message; signal: the one received.
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  /// The signal received (SIGINT, SIGTERM).
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Throws Interrupted ("interrupted by SIGINT: <what>") when the current stop is requested.
/// Cheap (an atomic load when not): loops over many items call it once per item.
void throw_if_interrupted(std::string_view what);

}  // namespace sgfpt::io
