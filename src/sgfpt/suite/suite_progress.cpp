#include <sgfpt/suite/suite_progress.hpp>

#include <unistd.h>

#include <algorithm>

#include <fmt/format.h>

#include <sgfpt/io/console.hpp>

namespace sgfpt::suite {

using Clock = std::chrono::steady_clock;

SuiteProgress::SuiteProgress(long total, bool quiet)
    : total_(total), quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1),
      start_(Clock::now()), last_draw_(start_) {}

SuiteProgress::~SuiteProgress() { close(); }

void SuiteProgress::skipped(bool ok) {
  std::lock_guard lock(mutex_);
  ++done_, ++skipped_;
  if (!ok) ++failures_;
  if (tty_) draw(false);
}

void SuiteProgress::finished(const std::string& id, const std::string& status, double wall_time_s) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (status != "ok") ++failures_;
  if (quiet_) return;
  if (tty_) draw(done_ == total_);
  else io::print_quietly(stderr, fmt::format("[{}/{}] {} {} ({:.3f} s)\n", done_, total_, id, status, wall_time_s));
}

void SuiteProgress::draw(bool force) {
  if (quiet_ || closed_) return;
  const auto now = Clock::now();
  if (!force && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const long timed = done_ - skipped_;
  std::string eta = "?";
  if (timed > 0) eta = fmt::format("{:.1f} s", elapsed / static_cast<double>(timed) * static_cast<double>(total_ - done_));
  constexpr int width = 30;
  const int filled = total_ > 0 ? static_cast<int>(width * done_ / total_) : width;
  io::print_quietly(stderr, fmt::format("\r[{:#<{}}{:.<{}}] {}/{}  failures {}  elapsed {:.1f} s  ETA {}\033[K",
                                        "", filled, "", width - filled, done_, total_, failures_, elapsed, eta));
}

void SuiteProgress::close() {
  std::lock_guard lock(mutex_);
  if (closed_) return;
  if (tty_ && !quiet_) {
    draw(true);
    io::print_quietly(stderr, "\n");
  }
  closed_ = true;
}

}  // namespace sgfpt::suite
