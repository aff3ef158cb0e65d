// Helpers for the suite tests: temporary directories, running the sgfpt executable, and the
// comparison of two suite output directories byte for byte except the wall times and provenance.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace suite_test {
namespace fs = std::filesystem;

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh directory under the system's temporary directory, removed at the end.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("sgfpt_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path operator/(const std::string& p) const { return path / p; }
};

struct Result {
  int code = -1;
  std::string err;
};

// Runs `sgfpt <args>` (a shell command line), stderr captured, stdout discarded.
inline Result sgfpt(const std::string& args, const fs::path& scratch) {
  const fs::path err = scratch / "stderr.txt";
  const std::string cmd = std::string("'") + SGFPT_EXE + "' " + args + " >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err);
  return r;
}

// `sgfpt ARGS` run by the shell in `cwd` (stdin /dev/null, stdout discarded), stderr captured
// in a file outside `cwd`, so that what `cwd` holds is only what the command left.
inline Result sgfpt_in(const fs::path& cwd, const std::string& args) {
  static int calls = 0;
  const fs::path err = fs::temp_directory_path() / ("sgfpt-test-stderr-" + std::to_string(::getpid()) + "-" + std::to_string(++calls));
  const std::string cmd = "cd '" + cwd.string() + "' && '" + SGFPT_EXE + "' " + args + " >/dev/null 2>'" +
                          err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err);
  fs::remove(err);
  return r;
}

inline bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// summary.csv without its last column (wall_time_s).
inline std::string without_wall_times(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// Files below `root`, relative, sorted; without inputs/ (the copies of the input files, which
// depend on how the suite was given, not on what it computed).
inline std::vector<std::string> files_below(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) {
      const std::string rel = fs::relative(e.path(), root).string();
      if (!rel.starts_with("inputs/")) out.push_back(rel);
    }
  std::sort(out.begin(), out.end());
  return out;
}

// A manifest's entries that name something on disk, as a set of lines: the order in which
// threads and ranks record runs varies, and a recorded file that was later removed (by hand, or
// a killed writer's) is no difference. Without inputs/ (as files_below).
inline std::string manifest_set(const fs::path& manifest) {
  std::istringstream in(read_text(manifest));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    const auto entry = nlohmann::json::parse(line, nullptr, false);
    std::error_code ec;
    if (!line.starts_with("\"inputs/") && entry.is_string() &&
        fs::exists(fs::symlink_status(manifest.parent_path() / entry.get<std::string>(), ec)))
      lines.push_back(line);
  }
  std::sort(lines.begin(), lines.end());
  lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// "" when a and b hold the same files with the same bytes, wall times and provenance aside
// (every .json compared with "provenance" and "wall_time_s" removed); else the first difference.
inline std::string compare_dirs(const fs::path& a, const fs::path& b) {
  const auto fa = files_below(a), fb = files_below(b);
  if (fa != fb) return "different file lists (" + std::to_string(fa.size()) + " vs " + std::to_string(fb.size()) + ")";
  for (const std::string& f : fa) {
    std::string ta = read_text(a / f), tb = read_text(b / f);
    if (f == "summary.csv") {
      ta = without_wall_times(ta), tb = without_wall_times(tb);
    } else if (fs::path(f).filename() == ".sgfpt-manifest.jsonl") {
      ta = manifest_set(a / f), tb = manifest_set(b / f);
    } else if (fs::path(f).extension() == ".json") {
      // summary.json, suite.json and the CSV files' *.provenance.json: without "provenance"
      // (host, build, start time, command line) and "wall_time_s", which differ by design.
      auto ja = nlohmann::ordered_json::parse(ta), jb = nlohmann::ordered_json::parse(tb);
      for (const char* key : {"provenance", "wall_time_s"}) ja.erase(key), jb.erase(key);
      ta = ja.dump(), tb = jb.dump();
    }
    if (ta != tb) return f + " differs";
  }
  return "";
}

// A short descriptor for fast suites (inline JSON text): fully soft adaptive SGFPT.
inline std::string quick_base(double duration, int every) {
  return R"({"name": "quick", "duration": )" + std::to_string(duration) +
         R"(, "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                        "q2": {"offset": 0.0, "terms": [{"amplitude": 0.5, "omega": 0.9}]}},
   "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
   "controller": {"model": {"kind": "fully_soft"},
                  "adaptation": {"kind": "sgfpt", "A": -8.0, "tuner": {"kind": "forgetting_buffer"}}},
   "integrator": {"kind": "euler", "step": 1e-4}, "metrics": {"from": 0.5},
   "output": {"every": )" + std::to_string(every) + "}}";
}

}  // namespace suite_test
