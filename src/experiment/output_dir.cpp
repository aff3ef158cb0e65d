#include "experiment/output_dir.hpp"

#include <fcntl.h>
#include <pwd.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiment/io_error.hpp"

#ifndef SGFPT_VERSION
#define SGFPT_VERSION "unknown"
#endif

namespace sgfpt::experiment {
namespace fs = std::filesystem;

const char* version() { return SGFPT_VERSION; }

std::string_view kind_name(OutputKind k) {
  switch (k) {
    case OutputKind::run: return "run";
    case OutputKind::suite: return "suite";
    case OutputKind::accuracy: return "accuracy";
    case OutputKind::plot: return "plot";
    case OutputKind::fuzzy_export: return "fuzzy_export";
  }
  return "?";
}

std::string unique_suffix() {
  std::random_device rd;
  return fmt::format("{}-{:08x}", ::getpid(), rd());
}

namespace {

// "lnk/" names the link itself, not its target; "/" stays "/".
fs::path without_trailing_separators(const fs::path& p) {
  std::string s = p.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

fs::path resolved_path(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) return p.lexically_normal();
  fs::path r = fs::weakly_canonical(abs, ec);
  return ec ? abs.lexically_normal() : r;
}

// Whether `ancestor` is `p` or one of its ancestors (both resolved).
bool contains(const fs::path& ancestor, const fs::path& p) {
  auto a = ancestor.begin(), b = p.begin();
  for (; a != ancestor.end(); ++a, ++b) {
    if (a->empty()) continue;  // a trailing separator
    if (b == p.end() || *a != *b) return false;
  }
  return true;
}

std::optional<fs::path> home_directory() {
  const char* h = std::getenv("HOME");
  std::string home = h && *h ? h : "";
  if (home.empty())
    if (const passwd* pw = ::getpwuid(::getuid()); pw && pw->pw_dir) home = pw->pw_dir;
  if (home.empty()) return std::nullopt;
  return resolved_path(home);
}

bool pid_alive(long pid) {
  if (pid <= 0) return false;
  if (pid == ::getpid()) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// Removes leftovers of killed sgfpt processes next to `final_dir`: ".NAME.tmp-PID-HEX" whose
// process is gone and which are sgfpt temporaries (remove_temporary checks the marker).
void remove_stale_siblings(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  const std::string prefix = "." + name + ".";
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    if (!entry.starts_with(prefix) || !is_temporary_name(entry)) continue;
    if (pid_alive(temporary_name_pid(entry))) continue;
    remove_temporary(it->path());
  }
}

}  // namespace

void write_marker(const fs::path& dir, OutputKind kind) {
  const nlohmann::json m = {{"sgfpt_output", std::string(kind_name(kind))},
                            {"version", version()}};
  const fs::path tmp = dir / fmt::format(".marker.tmp-{}", unique_suffix());
  {
    std::ofstream o(tmp, std::ios::binary);
    o << m.dump() << "\n";
    o.close();
    if (!o) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw IoError(fmt::format("cannot write {}: {}", (dir / kMarkerName).string(),
                                std::strerror(errno != 0 ? errno : EIO)));
    }
  }
  std::error_code ec;
  fs::rename(tmp, dir / kMarkerName, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(fmt::format("cannot write {}", (dir / kMarkerName).string()));
  }
}

std::optional<std::string> marker_kind(const fs::path& dir) {
  const fs::path file = dir / kMarkerName;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(file, ec);
  if (ec || st.type() != fs::file_type::regular) return std::nullopt;  // never a link
  if (fs::file_size(file, ec) > 4096 || ec) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("sgfpt_output") || !j["sgfpt_output"].is_string())
    return std::nullopt;
  return j["sgfpt_output"].get<std::string>();
}

OutputTarget check_output(const fs::path& out, OutputKind kind, bool replace,
                          std::span<const fs::path> inputs) {
  if (out.empty()) throw OutputRefused("the output path is empty");
  OutputTarget t;
  t.path = without_trailing_separators(out);
  const std::string shown = t.path.string();
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(t.path, ec);
  if (st.type() == fs::file_type::symlink)
    throw OutputRefused(fmt::format("{} is a symbolic link; sgfpt writes only to a real path "
                                    "(give the directory it points to, or a new path)", shown));
  t.resolved = resolved_path(t.path);
  t.exists = st.type() != fs::file_type::not_found && st.type() != fs::file_type::none;
  if (!t.exists) return t;

  const std::string what = fmt::format("an sgfpt {} directory", kind_name(kind));
  if (!replace)
    throw OutputRefused(fmt::format("{} exists; pass --force to replace it (only {} is "
                                    "replaced)", shown, what));
  if (st.type() != fs::file_type::directory)
    throw OutputRefused(fmt::format("{} is not a directory; --force replaces only {}", shown, what));
  if (t.resolved == t.resolved.root_path())
    throw OutputRefused(fmt::format("{} is the root directory; refusing to replace it", shown));
  if (const auto home = home_directory(); home && contains(t.resolved, *home))
    throw OutputRefused(fmt::format("{} is the home directory or holds it ({}); refusing to "
                                    "replace it", shown, home->string()));
  if (const fs::path cwd = resolved_path(fs::current_path(ec)); !ec && contains(t.resolved, cwd))
    throw OutputRefused(fmt::format("{} is the current directory or one of its ancestors; "
                                    "refusing to replace it", shown));
  for (const fs::path& input : inputs) {
    if (input.empty()) continue;
    const fs::path r = resolved_path(input);
    if (contains(t.resolved, r))
      throw OutputRefused(fmt::format("{} holds the input file {}; refusing to replace it",
                                      shown, input.string()));
  }
  const std::optional<std::string> marker = marker_kind(t.path);
  if (!marker)
    throw OutputRefused(fmt::format("{} has no sgfpt marker ({}): it was not written by sgfpt "
                                    "(or by a version before markers); refusing to replace it",
                                    shown, kMarkerName));
  if (*marker != kind_name(kind))
    throw OutputRefused(fmt::format("{} is an sgfpt {} directory, not {}; refusing to replace it",
                                    shown, *marker, what));
  return t;
}

bool check_file_directory(const fs::path& dir_given, OutputKind kind) {
  const fs::path dir = without_trailing_separators(dir_given);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (st.type() == fs::file_type::symlink)
    throw OutputRefused(fmt::format("{} is a symbolic link; give a real directory", dir.string()));
  if (st.type() == fs::file_type::not_found || st.type() == fs::file_type::none) return true;
  if (st.type() != fs::file_type::directory)
    throw OutputRefused(fmt::format("{} exists and is not a directory", dir.string()));
  const std::optional<std::string> marker = marker_kind(dir);
  if (!marker || *marker != kind_name(kind))
    throw OutputRefused(fmt::format(
        "{} exists and is not an sgfpt {} directory ({}); give a new directory, and sgfpt "
        "creates it", dir.string(), kind_name(kind), marker ? "it is a " + *marker + " directory"
                                                           : std::string("no sgfpt marker")));
  return false;
}

void prepare_file_directory(const fs::path& dir_given, OutputKind kind) {
  if (!check_file_directory(dir_given, kind)) return;
  const fs::path dir = without_trailing_separators(dir_given);
  std::error_code ec;
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  if (!fs::create_directory(dir, ec) || ec)
    throw IoError(fmt::format("cannot create {}: {}", dir.string(), ec ? ec.message() : "it appeared meanwhile"));
  write_marker(dir, kind);
}

bool is_temporary_name(std::string_view name) {
  if (!name.starts_with('.')) return false;
  for (std::string_view tag : {".tmp-", ".old-"}) {
    const std::size_t at = name.rfind(tag);
    if (at == std::string_view::npos || at == 0) continue;
    const std::string_view rest = name.substr(at + tag.size());  // PID-HEX
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string_view::npos || dash + 1 == rest.size()) continue;
    const auto digits = [](std::string_view s, bool hex) {
      for (char c : s)
        if (!(c >= '0' && c <= '9') && !(hex && ((c >= 'a' && c <= 'f'))) ) return false;
      return true;
    };
    if (digits(rest.substr(0, dash), false) && digits(rest.substr(dash + 1), true)) return true;
  }
  return false;
}

long temporary_name_pid(std::string_view name) {
  for (std::string_view tag : {".tmp-", ".old-"}) {
    const std::size_t at = name.rfind(tag);
    if (at == std::string_view::npos) continue;
    const std::string_view rest = name.substr(at + tag.size());
    long pid = 0;
    const auto r = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
    if (r.ec == std::errc() && r.ptr != rest.data()) return pid;
  }
  return 0;
}

bool remove_temporary(const fs::path& path) {
  if (!is_temporary_name(path.filename().string())) return false;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (ec) return false;
  if (st.type() == fs::file_type::directory) {
    if (!marker_kind(path) && !fs::is_empty(path, ec)) return false;  // not ours
    fs::remove_all(path, ec);
    return !ec;
  }
  return fs::remove(path, ec) && !ec;  // a file or a link (the link, not its target)
}

DirectoryLock::DirectoryLock(const fs::path& dir) {
  const fs::path file = dir / kMarkerName;
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd_ < 0)
    throw OutputRefused(fmt::format("cannot lock {}: {}", dir.string(), std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw OutputRefused(fmt::format("{} is in use by another sgfpt process (it holds the lock "
                                      "on {}); wait for it to finish or stop it", dir.string(),
                                      kMarkerName));
    throw OutputRefused(fmt::format("cannot lock {}: {}", dir.string(), std::strerror(err)));
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

DirectoryLock& DirectoryLock::operator=(DirectoryLock&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

StagedDirectory::StagedDirectory(fs::path final_dir, OutputKind kind, bool replace,
                                 bool clean_stale)
    : final_(without_trailing_separators(final_dir)), kind_(kind), replace_(replace) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(final_, ec)) && !replace_)
    throw OutputRefused(fmt::format("{} exists; pass --force to replace it", final_.string()));
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw IoError(fmt::format("cannot create {}: {}", parent.string(), ec.message()));
  if (clean_stale) remove_stale_siblings(parent, final_.filename().string());
  tmp_ = parent / fmt::format(".{}.tmp-{}", final_.filename().string(), unique_suffix());
  if (!fs::create_directory(tmp_, ec) || ec)
    throw IoError(fmt::format("cannot create {}: {}", tmp_.string(), ec.message()));
  try {
    write_marker(tmp_, kind_);
  } catch (...) {
    fs::remove_all(tmp_, ec);  // our own, just made
    throw;
  }
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);  // sgfpt's own temporary directory
}

void StagedDirectory::commit() {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(final_, ec);
  const bool exists = st.type() != fs::file_type::not_found && st.type() != fs::file_type::none;
  if (!exists) {
    // NOREPLACE: a directory that appeared meanwhile (even an empty one) is never replaced.
    if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, final_.c_str(), RENAME_NOREPLACE) != 0) {
      const int err = errno;
      if (err == EEXIST) throw IoError(fmt::format("{} appeared meanwhile; not replaced", final_.string()));
      if (err != EINVAL && err != ENOSYS)
        throw IoError(fmt::format("cannot rename {} to {}: {}", tmp_.string(), final_.string(), std::strerror(err)));
      fs::rename(tmp_, final_, ec);  // a file system without renameat2 flags
      if (ec) throw IoError(fmt::format("cannot rename {} to {}: {}", tmp_.string(), final_.string(), ec.message()));
    }
    committed_ = true;
    return;
  }
  // The target is checked again just before the swap: only a marked directory of this kind.
  if (!replace_) throw IoError(fmt::format("{} appeared meanwhile; not replaced", final_.string()));
  const std::optional<std::string> marker = marker_kind(final_);
  if (st.type() != fs::file_type::directory || !marker || *marker != kind_name(kind_))
    throw OutputRefused(fmt::format("{} is not an sgfpt {} directory; refusing to replace it",
                                    final_.string(), kind_name(kind_)));
  if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    fs::remove_all(tmp_, ec);  // now the old result, under our temporary name
    return;
  }
  const int err = errno;
  if (err != EINVAL && err != ENOSYS)
    throw IoError(fmt::format("cannot swap {} into {}: {}", tmp_.string(), final_.string(), std::strerror(err)));
  // No RENAME_EXCHANGE on this file system: move the old aside, then the new in (a kill between
  // the two renames leaves the old result whole under the .old- name).
  const fs::path old = final_.parent_path() / fmt::format(".{}.old-{}", final_.filename().string(), unique_suffix());
  fs::rename(final_, old, ec);
  if (ec) throw IoError(fmt::format("cannot move {} aside: {}", final_.string(), ec.message()));
  fs::rename(tmp_, final_, ec);
  if (ec) {
    std::error_code back;
    fs::rename(old, final_, back);
    throw IoError(fmt::format("cannot rename {} to {}: {}", tmp_.string(), final_.string(), ec.message()));
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace sgfpt::experiment
