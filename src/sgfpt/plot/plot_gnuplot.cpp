#include <sgfpt/plot/plot_gnuplot.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

#include <fmt/format.h>

#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/io/run_writer.hpp>

extern char** environ;

namespace sgfpt::plot {
using namespace sgfpt::io;  // the layer below
namespace fs = std::filesystem;

namespace {

constexpr const char* kInstallHint =
    "gnuplot draws the figures; install it with `apt-get install gnuplot-nox` (Debian/Ubuntu, "
    "as root), or pass --gnuplot PATH. The data files and the .gp scripts were written; draw "
    "them later with `gnuplot NAME.gp` in their directory";

bool executable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

std::string figure_text(std::string_view text) {
  std::string s = printable(text);  // C0, DEL, C1 and invalid UTF-8 as \xNN; valid UTF-8 kept
  // U+2028 and U+2029 (E2 80 A8, E2 80 A9): printable keeps them, cairo breaks the line there.
  for (std::size_t at = s.find("\xe2\x80"); at != std::string::npos; at = s.find("\xe2\x80", at + 1))
    if (at + 2 < s.size() && (s[at + 2] == '\xa8' || s[at + 2] == '\xa9'))
      s.replace(at, 3, s[at + 2] == '\xa8' ? "\\xe2\\x80\\xa8" : "\\xe2\\x80\\xa9");
  return s;
}

std::string dat_field(std::string_view text) {
  std::string s = figure_text(text);
  std::replace(s.begin(), s.end(), ',', ';');  // the .dat is CSV
  std::replace(s.begin(), s.end(), '"', '\'');  // gnuplot reads a field from a '"' to the next as one
  return s;
}

bool is_figure_text(std::string_view text) { return figure_text(text) == text; }

std::string quote(std::string_view text) {
  std::string q = "'";
  for (char c : figure_text(text)) {
    if (c == '\'') q += "''";  // gnuplot's single-quoted strings double the quote
    else q += c;
  }
  return q + "'";
}

std::string number(double x) { return fmt::format("{}", x); }

std::string title_line(std::string_view title) {
  return "set title " + quote(title) + " noenhanced\n";
}

std::vector<std::string> parse_formats(std::string_view list, std::string_view option) {
  const auto bad = [&](const std::string& why) {
    return PlotInputError(fmt::format("{} '{}': {}; expected a comma-separated list of png, svg, "
                                      "pdf (each at most once), e.g. png,svg,pdf",
                                      option, list, why));
  };
  std::vector<std::string> formats;
  std::string_view rest = list;
  while (true) {
    const size_t comma = rest.find(',');
    const std::string item(rest.substr(0, comma));
    if (item.empty()) throw bad("empty format");
    if (std::find(std::begin(kFormats), std::end(kFormats), item) == std::end(kFormats))
      throw bad("unknown format '" + item + "'");
    if (std::find(formats.begin(), formats.end(), item) != formats.end())
      throw bad("'" + item + "' given twice");
    formats.push_back(item);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return formats;
}

std::string terminal(int width, int height, std::string_view font, double linewidth) {
  // pdfcairo sizes are in inches; at 72 pt/in its fonts and lines scale as on the PNG canvas.
  return fmt::format(
      "if (fmt eq 'svg') {{\n"
      "  set terminal svg size {0},{1} enhanced font '{2}' linewidth {3} background '#ffffff'\n"
      "}} else {{ if (fmt eq 'pdf') {{\n"
      "  set terminal pdfcairo size {4}in,{5}in enhanced font '{2}' linewidth {3}\n"
      "}} else {{\n"
      "  set terminal pngcairo size {0},{1} enhanced font '{2}' linewidth {3}\n"
      "}} }}\n"
      "set output out\n",
      width, height, font, number(linewidth), number(width / 72.0), number(height / 72.0));
}

std::string script_text(const Figure& f) {
  // The name as a comment shows it (a line break would end the comment): sgfpt's own figure
  // names are figure text already, and a name from the user is refused unless it is.
  return fmt::format(
      "# {0}.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot {0}.gp`\n"
      "# in this directory (the data are read by relative path); `gnuplot -e \"fmt='svg'\" {0}.gp`\n"
      "# or fmt='pdf' draws {0}.svg or {0}.pdf.\n"
      "if (!exists(\"fmt\")) fmt = 'png'\n"
      "if (!exists(\"out\")) out = {1}.'.'.fmt\n"
      "{3}"
      "set encoding utf8\n"
      "set datafile separator ','\n"
      "set grid\n"
      "set key box opaque spacing 1.3\n"
      "{2}"
      "unset output\n",
      figure_text(f.name), quote(f.name), f.body, terminal(1200, 800, "Sans,16", 2));
}

std::vector<fs::path> figure_outputs(const fs::path& dir, const std::vector<Figure>& figures,
                                     const std::vector<std::string>& formats) {
  std::vector<fs::path> out;
  for (const Figure& f : figures) {
    for (const DataFile& d : f.data) out.push_back(dir / d.name);
    out.push_back(dir / (f.name + ".gp"));
    for (const std::string& format : formats) out.push_back(dir / (f.name + "." + format));
  }
  return out;
}

void check_outputs(const std::vector<fs::path>& paths, const std::vector<fs::path>& directories) {
  std::string first;
  std::vector<std::string> more;
  const auto check = [&](const fs::path& p, bool directory) {
    try {
      check_claim(p, directory);
    } catch (const OutputRefused& e) {
      if (first.empty()) first = e.what();
      else if (std::find(more.begin(), more.end(), p.string()) == more.end()) more.push_back(p.string());
    }
  };
  for (const fs::path& d : directories) check(d, true);
  for (const fs::path& p : paths) check(p, false);
  if (first.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < more.size() && i < 9; ++i) list += "\n  " + more[i];
  if (more.size() > 9) list += "\n  …";
  throw OutputRefused(more.empty() ? first
                                   : fmt::format("{}; the same for {} more of the files it would write:{}", first,
                                                 more.size(), list));
}

void write_data(const fs::path& dir, const std::vector<Figure>& figures) {
  for (const Figure& f : figures)
    for (const DataFile& d : f.data) write_file_atomically(dir / d.name, d.text);
}

void write_scripts(const fs::path& dir, const std::vector<Figure>& figures) {
  for (const Figure& f : figures) write_file_atomically(dir / (f.name + ".gp"), script_text(f));
}

std::string find_gnuplot(const std::string& requested) {
  if (!requested.empty() && requested.find('/') != std::string::npos) {
    if (executable_file(requested)) return requested;
    throw GnuplotMissing(fmt::format("--gnuplot {}: no such executable file. {}", requested,
                                     kInstallHint));
  }
  const std::string name = requested.empty() ? "gnuplot" : requested;
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "/usr/local/bin:/usr/bin:/bin";
  while (true) {
    const size_t colon = rest.find(':');
    const std::string_view entry = rest.substr(0, colon);
    const fs::path candidate = fs::path(entry.empty() ? "." : std::string(entry)) / name;
    if (executable_file(candidate)) return candidate.string();
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  throw GnuplotMissing(fmt::format("{} not found on PATH. {}", name, kInstallHint));
}

namespace {

// gnuplot's exit status. A signal to us (a figure of a long series takes gnuplot minutes) stops
// gnuplot and what it started, its process group: SIGTERM, then SIGKILL half a second later; and
// once gnuplot has ended, SIGKILL to what is left of the group before gnuplot is reaped (until
// then its pid, the group's id, cannot be reused).
int wait_for(pid_t pid, const std::string& gnuplot) {
  auto nap = std::chrono::microseconds(500);  // short for the quick figures, 20 ms at most
  auto killed_at = std::chrono::steady_clock::time_point();
  for (;;) {
    siginfo_t info{};
    const int r = ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT);
    if (r == 0 && info.si_pid == pid) {
      if (killed_at != std::chrono::steady_clock::time_point()) ::kill(-pid, SIGKILL);
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) throw IoError(fmt::format("waiting for {}: {}", gnuplot, std::strerror(errno)));
      return status;
    }
    if (r < 0 && errno != EINTR) throw IoError(fmt::format("waiting for {}: {}", gnuplot, std::strerror(errno)));
    if (interrupt_flag()->load()) {
      const auto now = std::chrono::steady_clock::now();
      if (killed_at == std::chrono::steady_clock::time_point()) {
        ::kill(-pid, SIGTERM);
        killed_at = now;
      } else if (now - killed_at > std::chrono::milliseconds(500)) {
        ::kill(-pid, SIGKILL);
      }
    }
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::microseconds(20'000));
  }
}

void render_one(const std::string& gnuplot, const fs::path& dir, const std::string& name,
                const std::string& format) {
  const std::string image = name + "." + format;
  claim_output(dir / image);  // gnuplot writes it: recorded first, and never over someone else's
  const std::string tmp = fmt::format(".{}.tmp-{}", image, unique_suffix());
  const std::string script = name + ".gp";
  const std::string assign = "fmt=" + quote(format) + "; out=" + quote(tmp);
  std::vector<std::string> args{gnuplot, "-e", assign, "./" + script};  // a name "-x" is no option
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  // Its own process group, so that a stop reaches what it starts too (wait_for); outside the
  // terminal's foreground group, reading the terminal would stop it, so it reads /dev/null.
  // SIGPIPE as usual for it (the CLI ignores it, and exec keeps an ignored signal ignored).
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, gnuplot.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw GnuplotMissing(fmt::format("cannot start {}: {}. {}", gnuplot, std::strerror(rc),
                                     kInstallHint));
  }
  const fs::path tmp_path = dir / tmp;
  std::error_code ec;
  const int status = wait_for(pid, gnuplot);
  if (interrupt_flag()->load()) {  // gnuplot stopped for our signal
    fs::remove(tmp_path, ec);
    throw_if_interrupted(fmt::format("while gnuplot drew {}", (dir / image).string()));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(tmp_path, ec);
    const std::string how = WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                              : fmt::format("signal {}", WTERMSIG(status));
    throw IoError(fmt::format("gnuplot failed on {} ({}, format {})", (dir / script).string(), how,
                              format));
  }
  if (!fs::is_regular_file(tmp_path, ec) || fs::file_size(tmp_path, ec) == 0) {
    fs::remove(tmp_path, ec);
    throw IoError(fmt::format("gnuplot wrote no image for {} (format {})", (dir / script).string(),
                              format));
  }
  fs::rename(tmp_path, dir / image, ec);
  if (ec) {
    fs::remove(tmp_path, ec);
    throw IoError(fmt::format("cannot rename {} to {}", tmp_path.string(), (dir / image).string()));
  }
}

}  // namespace

void render(const std::string& gnuplot, const fs::path& dir, const std::string& name,
            const std::vector<std::string>& formats) {
  for (const std::string& f : formats) render_one(gnuplot, dir, name, f);
}

}  // namespace sgfpt::plot
