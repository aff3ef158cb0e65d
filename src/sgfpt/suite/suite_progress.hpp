/// @file
/// Progress of a suite on stderr: a redrawn bar when stderr is a terminal (done/total, failures,
/// elapsed, ETA), one line per finished run otherwise, nothing when quiet. Thread-safe. A line
/// that cannot be written (a closed pipe) is dropped: the suite goes on (io/console.hpp).
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace sgfpt::suite {

/// A suite's progress on stderr (see the file's description), shared by its threads.
class SuiteProgress {
 public:
  /// For total runs; quiet: show nothing.
  SuiteProgress(long total, bool quiet);
  /// Ends the bar's line (close()).
  ~SuiteProgress();
  /// @{
  /// One per suite.
  SuiteProgress(const SuiteProgress&) = delete;
  SuiteProgress& operator=(const SuiteProgress&) = delete;
  /// @}

  /// A run found complete in DIR (--resume): counted as done, not timed for the ETA.
  void skipped(bool ok);
  /// A run ended with status (summary.json's): counted, a failure unless "ok", and shown with its wall time.
  void finished(const std::string& id, const std::string& status, double wall_time_s);
  void close();  ///< ends the bar's line

 private:
  void draw(bool force);

  std::mutex mutex_;
  long total_, done_ = 0, skipped_ = 0, failures_ = 0;
  bool quiet_, tty_, closed_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace sgfpt::suite
