#include "experiment/suite_runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <exception>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "experiment/run_writer.hpp"

namespace sgfpt::experiment {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q(1, '"');
  for (char c : s) {
    q.push_back(c);
    if (c == '"') q.push_back('"');
  }
  q.push_back('"');
  return q;
}

std::string csv_value(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "";
    case json::value_t::number_float: return fmt::format("{}", v.get<double>());
    case json::value_t::number_integer: return fmt::format("{}", v.get<long long>());
    case json::value_t::number_unsigned: return fmt::format("{}", v.get<unsigned long long>());
    case json::value_t::string: return csv_field(v.get<std::string>());
    default: return csv_field(v.dump());
  }
}

std::string suite_text(const Suite& suite) { return suite.resolved().dump(2) + "\n"; }

bool is_leftover(const std::string& name) {
  return name.starts_with(".") && (name.find(".tmp-") != std::string::npos ||
                                   name.find(".old-") != std::string::npos);
}

}  // namespace

std::string summary_header(const Suite& suite) {
  std::string h = "run,status";
  for (const std::string& c : suite.columns()) h.append(",").append(csv_field(c));
  return h + ",max_abs_error_1,max_abs_error_2,rms_error_1,rms_error_2,integrator_steps,"
             "rhs_evaluations,wall_time_s\n";
}

std::string summary_row(const Suite& suite, const SuiteRun& run, const json& s) {
  (void)suite;
  std::string row = csv_field(run.id);
  const auto add = [&row](const json& v) { row.append(",").append(csv_value(v)); };
  add(s.value("status", json()));
  for (const json& v : run.values) add(v);
  const json& m = s.at("metrics");
  for (const char* key : {"max_abs_error", "rms_error"})
    for (std::size_t j = 0; j < 2; ++j) add(m.at(key).at(j));
  add(s.at("integrator").at("steps"));
  add(s.at("integrator").at("rhs_evaluations"));
  add(s.at("wall_time_s"));
  row.append("\n");
  return row;
}

void prepare_output(const Suite& suite, const SuiteOptions& o) {
  std::error_code ec;
  const bool exists = fs::exists(o.out, ec);
  if (exists && !o.resume && !o.force)
    throw SuiteUsageError(fmt::format("{} exists; pass --resume to complete it or --force to replace it", o.out.string()));
  if (exists && o.force) {
    fs::remove_all(o.out, ec);
    if (ec) throw IoError(fmt::format("cannot remove {}: {}", o.out.string(), ec.message()));
  }
  if (exists && o.resume) {
    std::ifstream in(o.out / "suite.json", std::ios::binary);
    if (in) {
      std::ostringstream text;
      text << in.rdbuf();
      if (text.str() != suite_text(suite))
        throw SuiteUsageError(fmt::format("{} holds another suite (its suite.json differs); --resume needs the same suite, --force replaces it", o.out.string()));
    } else if (!fs::is_directory(o.out) || !fs::is_empty(o.out)) {
      throw SuiteUsageError(fmt::format("{} is not a suite's output directory (no suite.json)", o.out.string()));
    }
    for (const fs::directory_entry& e : fs::directory_iterator(o.out))
      if (is_leftover(e.path().filename().string())) fs::remove_all(e.path(), ec);
  }
  fs::create_directories(o.out, ec);
  if (ec) throw IoError(fmt::format("cannot create {}: {}", o.out.string(), ec.message()));
  write_file_atomically(o.out / "suite.json", suite_text(suite));
}

json read_run_summary(const fs::path& run_dir) {
  std::ifstream in(run_dir / "summary.json", std::ios::binary);
  if (!in) return json();
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return json();  // cannot happen for a renamed directory; treated as incomplete
  }
}

RunResult execute_run(const Suite& suite, long index, const fs::path& out) {
  RunResult r;
  r.id = suite.run_id(index);
  const fs::path dir = out / r.id;
  json s = read_run_summary(dir);
  if (s.is_null()) {
    const RunSummary summary = run_experiment(suite.config(index), dir, /*force=*/true);
    r.status = to_string(summary.status);
    r.wall_time_s = summary.wall_time_s;
  } else {
    r.skipped = true;
    r.status = s.value("status", "");
    r.wall_time_s = s.value("wall_time_s", 0.0);
  }
  return r;
}

long assemble_summary(const Suite& suite, const fs::path& out) {
  const fs::path file = out / "summary.csv";
  std::random_device rd;
  const fs::path tmp = out / fmt::format(".summary.csv.tmp-{}-{:08x}", ::getpid(), rd());
  long failures = 0;
  {
    std::ofstream o(tmp, std::ios::binary);
    o << summary_header(suite);
    for (long i = 0; i < suite.size(); ++i) {
      const SuiteRun run = suite.run(i);
      const json s = read_run_summary(out / run.id);
      if (s.is_null()) throw IoError(fmt::format("{} is missing its summary.json", (out / run.id).string()));
      if (s.value("status", "") != "ok") ++failures;
      o << summary_row(suite, run, s);
    }
    o.flush();
    if (!o) throw IoError(fmt::format("cannot write {}", tmp.string()));
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw IoError(fmt::format("cannot rename {} to {}: {}", tmp.string(), file.string(), ec.message()));
  return failures;
}

int resolve_jobs(int jobs) { return jobs > 0 ? jobs : std::max(1, omp_get_num_procs()); }

int run_suite(const Suite& suite, const SuiteOptions& o) {
  prepare_output(suite, o);
  const long n = suite.size();
  SuiteProgress progress(n, o.quiet);
  std::atomic<bool> stop{false};
  std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 1) num_threads(resolve_jobs(o.jobs))
  for (long i = 0; i < n; ++i) {
    if (stop.load()) continue;
    try {
      const RunResult r = execute_run(suite, i, o.out);
      if (r.skipped) progress.skipped(r.status == "ok");
      else progress.finished(r.id, r.status, r.wall_time_s);
    } catch (...) {
#pragma omp critical(sgfpt_suite_error)
      if (!error) error = std::current_exception();
      stop = true;
    }
  }
  progress.close();
  if (error) std::rethrow_exception(error);
  const long failures = assemble_summary(suite, o.out);
  if (!o.quiet)
    fmt::print(stderr, "{}: {} runs, {} not ok -> {}\n", suite.name(), n, failures,
               (o.out / "summary.csv").string());
  return failures == 0 ? 0 : 3;
}

}  // namespace sgfpt::experiment
