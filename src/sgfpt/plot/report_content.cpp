// What a run, a suite and an accuracy study show in `sgfpt report`: their tables, as the files
// hold them (CSV fields verbatim, JSON numbers as nlohmann writes them: shortest round trip).
#include <sgfpt/plot/report_internal.hpp>

#include <algorithm>
#include <map>
#include <regex>

#include <fmt/format.h>

#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Blocks x rows of a large summary.csv: seconds, so a signal is polled at every row.
constexpr const char* kReporting = "while the report was made";

std::string scalar_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

void flatten(const json& v, const std::string& key, DocTable& t) {
  if (v.is_object() && !v.empty()) {
    for (const auto& [k, sub] : v.items()) flatten(sub, key.empty() ? k : key + "/" + k, t);
  } else {
    t.rows.push_back({key, scalar_text(v)});
  }
}

json require_json(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw PlotInputError(fmt::format("{}: missing", file.string()));
  return read_json(file);
}

std::string name_or(const json& j, const std::string& fallback) {
  return j.is_object() && j.contains("name") && j["name"].is_string() && !j["name"].get<std::string>().empty()
             ? j["name"].get<std::string>()
             : fallback;
}

// The distinct values of a column in order of first appearance.
std::vector<std::string> distinct(const Table& t, size_t column) {
  std::vector<std::string> out;
  for (const auto& r : t.rows) {
    io::throw_if_interrupted(kReporting);
    if (std::find(out.begin(), out.end(), r[column]) == out.end()) out.push_back(r[column]);
  }
  return out;
}

// A CSV split into one table per value of its `block` column (the order of stats.csv).
void tables_per_block(const Table& t, const std::string& what, std::vector<DocItem>& out) {
  const size_t block = t.require("block");
  for (const std::string& b : distinct(t, block))
    out.push_back(DocItem::of_table(csv_table(t, fmt::format("{}, block {}", what, b),
                                              [&](const auto& r) { return r[block] == b; })));
}

}  // namespace

DocTable csv_table(const Table& t, const std::string& caption,
                   const std::function<bool(const std::vector<std::string>&)>& keep) {
  DocTable d{caption, t.header, {}};
  for (const auto& r : t.rows) {
    io::throw_if_interrupted(kReporting);
    if (!keep || keep(r)) d.rows.push_back(r);
  }
  return d;
}

DocTable json_table(const json& object, const std::string& caption, const std::vector<std::string>& skip) {
  DocTable t{caption, {"field", "value"}, {}};
  if (!object.is_object()) return t;
  for (const auto& [k, v] : object.items())
    if (std::find(skip.begin(), skip.end(), k) == skip.end()) flatten(v, k, t);
  return t;
}

ReportContent content_run(const fs::path& dir) {
  const json experiment = require_json(dir / "experiment.json");
  const json summary = require_json(dir / "summary.json");
  if (!summary.is_object()) throw PlotInputError(fmt::format("{}: expected an object", (dir / "summary.json").string()));
  ReportContent c;
  c.title = "Run " + name_or(experiment, dir.filename().string());
  const std::string status = summary.contains("status") ? scalar_text(summary["status"]) : "unknown";
  c.intro.push_back(fmt::format("A run directory written by sgfpt run ({}): status {}.",
                                dir.filename().string(), status));
  if (experiment.contains("description") && experiment["description"].is_string())
    c.intro.push_back(experiment["description"].get<std::string>());
  c.tables.push_back(DocItem::of_table(json_table(summary, "Status (summary.json)",
                                                  {"metrics", "final_state", "provenance"})));
  // Metrics: one row per metric, one column per joint.
  if (summary.contains("metrics") && summary["metrics"].is_object()) {
    const json& m = summary["metrics"];
    size_t joints = 0;
    for (const auto& [k, v] : m.items())
      if (v.is_array()) joints = std::max(joints, v.size());
    DocTable t{"Metrics (summary.json)", {"metric"}, {}};
    for (size_t j = 0; j < joints; ++j) t.header.push_back(fmt::format("joint {}", j + 1));
    DocTable scalars{"Metric settings (summary.json)", {"field", "value"}, {}};
    for (const auto& [k, v] : m.items()) {
      if (!v.is_array()) {
        scalars.rows.push_back({"metrics/" + k, scalar_text(v)});
        continue;
      }
      std::vector<std::string> row{k};
      for (size_t j = 0; j < joints; ++j) row.push_back(j < v.size() ? scalar_text(v[j]) : "");
      t.rows.push_back(std::move(row));
    }
    if (!t.rows.empty()) c.tables.push_back(DocItem::of_table(std::move(t)));
    if (!scalars.rows.empty()) c.tables.push_back(DocItem::of_table(std::move(scalars)));
  } else {
    c.tables.push_back(DocItem::paragraph("summary.json records no metrics."));
  }
  if (summary.contains("final_state") && summary["final_state"].is_array()) {
    DocTable t{"Final state (summary.json)", {"index", "value"}, {}};
    for (size_t i = 0; i < summary["final_state"].size(); ++i)
      t.rows.push_back({std::to_string(i), scalar_text(summary["final_state"][i])});
    c.tables.push_back(DocItem::of_table(std::move(t)));
  }
  c.descriptor = "experiment.json";
  c.provenance_files = {"summary.json"};
  return c;
}

ReportContent content_suite(const fs::path& dir) {
  const json suite = require_json(dir / "suite.json");
  std::error_code ec;
  if (!fs::is_regular_file(dir / "summary.csv", ec))
    throw PlotInputError(fmt::format("{}: missing (an unfinished suite? finish it with sgfpt suite "
                                     "--resume)", (dir / "summary.csv").string()));
  const Table summary = read_table(dir / "summary.csv");
  const size_t run = summary.require("run"), block = summary.require("block"), status = summary.require("status");
  const std::vector<std::string> blocks = distinct(summary, block);
  ReportContent c;
  c.title = "Suite " + name_or(suite, dir.filename().string());
  std::string list;
  for (const std::string& b : blocks) list += (list.empty() ? "" : ", ") + b;
  c.intro.push_back(fmt::format("A suite directory written by sgfpt suite ({}): {} runs in {} block{} ({}).",
                                dir.filename().string(), summary.rows.size(), blocks.size(),
                                blocks.size() == 1 ? "" : "s", list));
  if (suite.contains("description") && suite["description"].is_string())
    c.intro.push_back(suite["description"].get<std::string>());

  // Status counts per block (ok first, then the others as they first appear).
  std::vector<std::string> statuses{"ok"};
  for (const std::string& s : distinct(summary, status))
    if (s != "ok") statuses.push_back(s);
  DocTable counts{"Run statuses (summary.csv)", {"block", "runs"}, {}};
  for (const std::string& s : statuses) counts.header.push_back(s);
  auto count_row = [&](const std::string& label, const std::function<bool(const std::vector<std::string>&)>& in) {
    std::map<std::string, size_t> n;
    size_t all = 0;
    for (const auto& r : summary.rows) {
      io::throw_if_interrupted(kReporting);
      if (in(r)) ++n[r[status]], ++all;
    }
    std::vector<std::string> row{label, std::to_string(all)};
    for (const std::string& s : statuses) row.push_back(std::to_string(n[s]));
    counts.rows.push_back(std::move(row));
  };
  for (const std::string& b : blocks) count_row(b, [&](const auto& r) { return r[block] == b; });
  if (blocks.size() > 1) count_row("all", [](const auto&) { return true; });
  c.tables.push_back(DocItem::of_table(std::move(counts)));

  // The runs that did not end ok, with their message (first 20).
  DocTable failed{"Runs that did not end ok (first 20)", {"run", "block", "status", "message"}, {}};
  size_t n_failed = 0;
  const std::regex safe_id("[A-Za-z0-9_-][A-Za-z0-9._-]*");
  for (const auto& r : summary.rows) {
    io::throw_if_interrupted(kReporting);
    if (r[status] == "ok" || ++n_failed > 20) continue;
    std::string message;
    const fs::path s = dir / r[run] / "summary.json";
    if (std::regex_match(r[run], safe_id) && fs::is_regular_file(s, ec)) {
      try {
        const json j = read_json(s);
        if (j.contains("message")) message = scalar_text(j["message"]);
      } catch (const PlotInputError&) {
        message = "(summary.json unreadable)";
      }
    }
    failed.rows.push_back({r[run], r[block], r[status], message});
  }
  if (n_failed > 0) c.tables.push_back(DocItem::of_table(std::move(failed)));
  if (n_failed > 20) c.tables.push_back(DocItem::paragraph(fmt::format("{} runs did not end ok in all.", n_failed)));

  if (fs::is_regular_file(dir / "stats.csv", ec)) {
    c.tables.push_back(DocItem::paragraph("Statistics per block, metric and joint (stats.csv; docs/suites.md, Statistics)."));
    tables_per_block(read_table(dir / "stats.csv"), "stats.csv", c.tables);
  } else {
    c.tables.push_back(DocItem::paragraph("No stats.csv in this directory."));
  }
  if (fs::is_regular_file(dir / "compare.csv", ec)) {
    c.tables.push_back(DocItem::paragraph("Paired comparison with the baseline block (compare.csv, written by sgfpt compare)."));
    tables_per_block(read_table(dir / "compare.csv"), "compare.csv", c.tables);
  }
  c.descriptor = "suite.json";
  c.provenance_files = {"suite.json", "stats.provenance.json", "compare.provenance.json"};
  return c;
}

ReportContent content_accuracy(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / "accuracy.csv", ec))
    throw PlotInputError(fmt::format("{}: missing", (dir / "accuracy.csv").string()));
  const Table accuracy = read_table(dir / "accuracy.csv");
  const json study = require_json(dir / "study.json");
  ReportContent c;
  c.title = "Accuracy study " + name_or(study, dir.filename().string());
  c.intro.push_back(fmt::format("An accuracy-study directory written by sgfpt accuracy ({}): {} candidate rows.",
                                dir.filename().string(), accuracy.rows.size()));
  if (study.contains("description") && study["description"].is_string())
    c.intro.push_back(study["description"].get<std::string>());
  c.tables.push_back(DocItem::of_table(csv_table(accuracy, "accuracy.csv")));
  for (const char* f : {"orders.csv", "failures.csv"})
    if (fs::is_regular_file(dir / f, ec)) {
      const Table t = read_table(dir / f);
      if (t.rows.empty()) c.tables.push_back(DocItem::paragraph(fmt::format("{}: no rows.", f)));
      else c.tables.push_back(DocItem::of_table(csv_table(t, f)));
    }
  if (fs::is_regular_file(dir / "reference.json", ec)) {
    const json ref = read_json(dir / "reference.json");
    c.tables.push_back(DocItem::of_table(json_table(ref, "The reference run (reference.json)",
                                                    {"final_state", "self_convergence", "provenance"})));
  }
  c.descriptor = "study.json";
  c.provenance_files = {"reference.json"};
  return c;
}

}  // namespace sgfpt::plot
