#include <sgfpt/io/output_marker.hpp>

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/io_error.hpp>

#ifndef SGFPT_VERSION
#define SGFPT_VERSION "unknown"
#endif

namespace sgfpt::io {
namespace fs = std::filesystem;

const char* version() { return SGFPT_VERSION; }

std::string_view kind_name(OutputKind k) {
  switch (k) {
    case OutputKind::run: return "run";
    case OutputKind::suite: return "suite";
    case OutputKind::accuracy: return "accuracy";
    case OutputKind::plot: return "plot";
    case OutputKind::fuzzy_export: return "fuzzy_export";
    case OutputKind::paper: return "paper";
  }
  return "?";
}

std::string unique_suffix() {
  std::random_device rd;
  return fmt::format("{}-{:08x}", ::getpid(), rd());
}

void write_bytes_atomically(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.parent_path() / fmt::format(".{}.tmp-{}", file.filename().string(), unique_suffix());
  {
    errno = 0;
    std::ofstream o(tmp, std::ios::binary);
    o << text;
    o.close();  // flushes; a failed write (a full disk) or close shows as the failbit
    if (!o) {
      const int err = errno != 0 ? errno : EIO;
      std::error_code ec;
      fs::remove(tmp, ec);
      throw IoError(fmt::format("cannot write {}: {}", file.string(), std::strerror(err)));
    }
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw IoError(fmt::format("cannot rename {} to {}: {}", tmp.string(), file.string(), why));
  }
}

void write_marker(const fs::path& dir, OutputKind kind) {
  const nlohmann::json m = {{"sgfpt_output", std::string(kind_name(kind))},
                            {"version", version()}};
  write_bytes_atomically(dir / kMarkerName, m.dump() + "\n");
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

}  // namespace sgfpt::io
