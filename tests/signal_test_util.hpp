// Helpers for the tests that signal a background sgfpt: the child process, the CPU time it (and
// what it started) has used, and waiting for it with a deadline, so that a step that ignores a
// signal fails its test in seconds instead of hanging it.
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace signal_test {
namespace fs = std::filesystem;

// `/bin/sh -c "cd CWD && exec COMMAND"` in the background (the pid is COMMAND's), stderr to
// CWD/child.err, stdout discarded.
struct Child {
  pid_t pid = -1;
  fs::path err;
  Child(const std::string& command, const fs::path& cwd) : err(cwd / "child.err") {
    const std::string cmd = "cd '" + cwd.string() + "' && exec " + command + " >/dev/null 2>'" + err.string() + "'";
    const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
    if (::posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) pid = -1;
  }
  // `sgfpt ARGS` (the executable under test).
  static Child sgfpt(const std::string& args, const fs::path& cwd) {
    return Child("'" + std::string(SGFPT_EXE) + "' " + args, cwd);
  }
  // The exit code (128 + the signal that killed it), once it has ended.
  int wait() {
    int status = 0;
    if (pid > 0) ::waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  // Bytes the process has read so far (its read(2) calls), -1 once it is gone.
  long long bytes_read() const {
    std::ifstream io("/proc/" + std::to_string(pid) + "/io");
    std::string key;
    long long value = -1;
    while (io >> key >> value)
      if (key == "rchar:") return value;
    return -1;
  }
  // The exit code (128 + the signal that killed it), or -1 when it has not ended `seconds` after
  // the call (it is then killed).
  int wait_for(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (pid > 0) {
      const pid_t r = ::waitpid(pid, &status, WNOHANG);
      if (r == pid) {
        pid = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      if (std::chrono::steady_clock::now() > end) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        pid = -1;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return -1;
  }
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
};

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The fields of /proc/PID/stat after the command name (field 3 on), or none when it is gone.
inline std::vector<std::string> stat_fields(pid_t pid) {
  const std::string text = read_file("/proc/" + std::to_string(pid) + "/stat");
  const auto close = text.rfind(')');
  std::vector<std::string> out;
  if (close == std::string::npos) return out;
  std::istringstream in(text.substr(close + 2));
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

// The live processes whose parent is `pid`.
inline std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::vector<std::string> f = stat_fields(std::stoi(name));
    if (f.size() > 1 && f[0] != "Z" && std::stol(f[1]) == pid) out.push_back(std::stoi(name));
  }
  return out;
}

// CPU seconds (user + system) used by `pid` and its live descendants: how far a child is into
// its work, whatever the load of the machine.
inline double cpu_seconds(pid_t pid) {
  const std::vector<std::string> f = stat_fields(pid);
  double s = f.size() > 12 ? static_cast<double>(std::stol(f[11]) + std::stol(f[12])) / static_cast<double>(::sysconf(_SC_CLK_TCK)) : 0.0;
  for (const pid_t c : children_of(pid)) s += cpu_seconds(c);
  return s;
}

// Polls `ready` every 5 ms for up to `seconds`.
template <class F>
bool eventually(F ready, double seconds = 60) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// How much more CPU a child's work takes under AddressSanitizer (-Og: reading and parsing a large
// table, about 3x): a test that signals after a first stage waits that much longer there.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr double kSanitizerStretch = 4.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr double kSanitizerStretch = 4.0;
#else
inline constexpr double kSanitizerStretch = 1.0;
#endif
#else
inline constexpr double kSanitizerStretch = 1.0;
#endif

// Waits until the child has used `cpu` seconds of CPU time (it is well into the step under test).
inline bool busy_for(const Child& c, double cpu) {
  return eventually([&] { return cpu_seconds(c.pid) >= cpu; });
}

}  // namespace signal_test
